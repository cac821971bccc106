// From frame samples to the thesis's numbers: per-condition summaries (median,
// p10/p90, FPS), the OLS fits and the multi-way ANOVA of chapter 4, the baseline
// ratios, and the Pareto front of image error against frame time.
import { featureRatios, VARIANTS } from './baselines.js';
import { minMaxNormalize, summarize } from './stats/descriptive.js';
import { anova, factorialDesign, fitOLS } from './stats/linear-model.js';

/** The thesis's factor names (Table 4.2), and where each lives in a sample. */
export const FACTORS = Object.freeze({
	numPoint: 'points',
	scale: 'scale',
	texSize: 'texture', // edge length in px, 0 = no texture (Table 3.2's pixel/edge)
	light: 'light',
});

const finite = (values) => values.filter((v) => v != null && Number.isFinite(v));

/** One row per condition: wall and GPU summaries, FPS from the median wall time, image error. */
export function conditionSummaries(sweep) {
	return sweep.conditions.map((condition) => {
		const wall = summarize(condition.wall);
		const gpu = summarize(finite(condition.gpu));
		return {
			points: condition.points,
			scale: condition.scale,
			texture: condition.texture,
			light: condition.light,
			wall,
			gpu,
			fps: 1000 / wall.median,
			rmse: condition.error?.rmse ?? NaN,
			differing: condition.error?.differing ?? NaN,
		};
	});
}

/**
 * OLS and ANOVA on every frame, as the thesis on every FPS sample: factors and
 * FPS min–max normalised to [0, 1]. Factors with one level in the grid carry no
 * information and are left out (with their interactions).
 */
export function fitModels(samples) {
	const fps = samples.map((s) => 1000 / s.wallMs);
	const normalization = {};
	const factors = {};
	const constant = [];
	for (const [name, field] of Object.entries(FACTORS)) {
		const { values, min, max } = minMaxNormalize(samples.map((s) => s[field]));
		normalization[name] = { min, max };
		if (max > min) factors[name] = values;
		else constant.push(name);
	}
	const y = minMaxNormalize(fps);
	normalization.fps = { min: y.min, max: y.max };
	const names = Object.keys(factors);
	const parameters = 2 ** names.length;
	if (names.length === 0 || samples.length <= parameters + 1) {
		return {
			skipped: `${samples.length} frames and ${names.length} varying factors: too few to fit ${parameters} parameters`,
			normalization,
			constant,
		};
	}
	const ones = new Float64Array(samples.length).fill(1);
	const mainEffects = fitOLS(
		[ones, ...names.map((name) => factors[name])],
		['Intercept', ...names],
		y.values,
	);
	const design = factorialDesign(factors);
	const interactions = fitOLS(design.columns, design.names, y.values);
	return {
		n: samples.length,
		normalization,
		constant,
		mainEffects,
		interactions,
		anovaTypeOne: anova(factors, y.values, { type: 1 }),
		anovaTypeTwo: anova(factors, y.values, { type: 2 }),
	};
}

/** Baseline rows (summaries per variant and size) and the paired feature ratios at each size. */
export function baselineSummaries(baselines) {
	const sizes = [...new Set(baselines.results.map((r) => r.size))];
	return sizes.map((size) => {
		const results = baselines.results.filter((r) => r.size === size);
		const frames = (field) => Object.fromEntries(results.map((r) => [r.variant, r[field]]));
		const wallRatios = featureRatios(frames('wall'));
		const reference = results.find((r) => r.variant === VARIANTS[0].name);
		const rows = results.map((r) => ({
			variant: r.variant,
			wall: summarize(r.wall),
			gpu: summarize(finite(r.gpu)),
			// per-frame ratio to PointsMaterial at the same camera time, median over frames
			ratio: summarize(r.wall.map((ms, i) => ms / reference.wall[i])).median,
			rmse: r.error?.rmse ?? NaN,
			differing: r.error?.differing ?? NaN,
		}));
		const gpuFrames = Object.fromEntries(
			results.map((r) => [r.variant, r.gpu.map((ms) => ms ?? NaN)]),
		);
		return { size, rows, ratios: wallRatios, gpuRatios: featureRatios(gpuFrames) };
	});
}

/**
 * The conditions no other condition beats on both frame time and image error
 * (lower is better on both), fastest first.
 * @param {{ time: number, error: number }[]} points
 */
export function paretoFront(points) {
	const sorted = points
		.filter((p) => Number.isFinite(p.time) && Number.isFinite(p.error))
		.sort((a, b) => a.time - b.time || a.error - b.error);
	const front = [];
	let best = Infinity;
	for (const point of sorted) {
		if (point.error < best) {
			front.push(point);
			best = point.error;
		}
	}
	return front;
}
