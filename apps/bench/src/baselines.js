// The baselines: three.js's PointsMaterial against PointPropertiesMaterial with
// every feature off, then one feature at a time, all at a constant point size on
// the same points and camera path, so that the ratios are the features' cost.
import { quantileSorted } from './stats/descriptive.js';

/** The ladder of variants, in the order they run (each round runs all of them). */
export const VARIANTS = Object.freeze([
	{ name: 'three.js PointsMaterial', geometry: 'float32', material: 'three' },
	{ name: 'PointProperties, all off', geometry: 'float32', material: 'pointprops' },
	{ name: 'PointProperties, all off, Int16+Uint8', geometry: 'int16', material: 'pointprops' },
	{ name: '+ round', geometry: 'int16', material: 'pointprops', shape: 'round' },
	{
		name: '+ round + texture',
		geometry: 'int16',
		material: 'pointprops',
		shape: 'round',
		texture: true,
	},
	{
		name: '+ round + sphere lighting, 1 light',
		geometry: 'int16',
		material: 'pointprops',
		shape: 'round',
		lighting: 'sphere',
		lights: 1,
	},
	{
		name: '+ round + sphere lighting, 4 lights',
		geometry: 'int16',
		material: 'pointprops',
		shape: 'round',
		lighting: 'sphere',
		lights: 4,
	},
]);

export const MAX_LIGHTS = 4;

/**
 * The ratios the report prints. `frames` maps variant name → frame times (ms) in
 * run order; the i-th frame of every variant is at the same camera time, so each
 * ratio is the median over frames of the per-frame ratio: the camera's path
 * changes frame times several-fold, and pairing cancels that.
 * @param {Record<string, number[]>} frames
 * @returns {{ label: string, ratio: number, note?: string }[]}
 */
export function featureRatios(frames) {
	const t = (index) => frames[VARIANTS[index].name];
	const pairedMedian = (perFrame) => {
		const values = t(0)
			.map((_, i) => perFrame(i))
			.filter(Number.isFinite)
			.sort((a, b) => a - b);
		return values.length ? quantileSorted(values, 0.5) : NaN;
	};
	const ratio = (a, b) => pairedMedian((i) => t(a)[i] / t(b)[i]);
	return [
		{
			label: 'PointProperties all off / PointsMaterial (same Float32 data)',
			ratio: ratio(1, 0),
			note: 'target ≤ 1.05',
		},
		{ label: 'Int16+Uint8 data / Float32 data (all off)', ratio: ratio(2, 1) },
		{ label: 'round / square', ratio: ratio(3, 2) },
		{ label: 'texture / no texture (round)', ratio: ratio(4, 3) },
		{ label: 'sphere lighting, 1 light / unlit (round)', ratio: ratio(5, 3) },
		{
			label: 'each further directional light / unlit (round)',
			ratio: pairedMedian((i) => 1 + (t(6)[i] - t(5)[i]) / (MAX_LIGHTS - 1) / t(3)[i]),
			note: `1 + (t(${MAX_LIGHTS} lights) − t(1 light)) / ${MAX_LIGHTS - 1} / t(unlit)`,
		},
	];
}
