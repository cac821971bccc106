// ColorInterpolator: SFColor key values. X3D interpolates colours in HSV (19775-1,
// 19.4.1), three.js's ColorKeyframeTrack linearly in RGB; so every key interval
// between two different colours is resampled at HSV_STEPS points, and three.js
// interpolates linearly between those (within about 1/255 of the HSV curve).
import ColorInterpolatorType from '../../../core/nodes/Interpolation/ColorInterpolator.js';
import { buildNothing, readKeyframes } from './keyframes.js';

const HSV_STEPS = 16;

function keyframes(node, context) {
	const frames = readKeyframes(node, context, 3);
	// STEP jumps from key colour to key colour: nothing to resample.
	return frames && (frames.discrete ? frames : { ...resampleHSV(frames), discrete: false });
}

/** Keys and sRGB values with HSV_STEPS − 1 samples added inside each interval of different colours. */
function resampleHSV({ keys, values }) {
	const outKeys = [keys[0]];
	const outValues = [values[0], values[1], values[2]];
	for (let i = 1; i < keys.length; i++) {
		const from = values.subarray((i - 1) * 3, i * 3);
		const to = values.subarray(i * 3, i * 3 + 3);
		const differ = from[0] !== to[0] || from[1] !== to[1] || from[2] !== to[2];
		if (differ && keys[i] > keys[i - 1]) {
			const a = rgbToHsv(from);
			const b = rgbToHsv(to);
			for (let step = 1; step < HSV_STEPS; step++) {
				const t = step / HSV_STEPS;
				outKeys.push(keys[i - 1] + (keys[i] - keys[i - 1]) * t);
				outValues.push(...hsvToRgb(lerpHsv(a, b, t)));
			}
		}
		outKeys.push(keys[i]);
		outValues.push(to[0], to[1], to[2]);
	}
	return { keys: Float64Array.from(outKeys), values: Float32Array.from(outValues), width: 3 };
}

/** Hue in [0, 1), saturation, value. */
function rgbToHsv([r, g, b]) {
	const max = Math.max(r, g, b);
	const delta = max - Math.min(r, g, b);
	let h = 0;
	if (delta > 0) {
		if (max === r) h = ((g - b) / delta) % 6;
		else if (max === g) h = (b - r) / delta + 2;
		else h = (r - g) / delta + 4;
		h = (h / 6 + 1) % 1;
	}
	return [h, max > 0 ? delta / max : 0, max];
}

function hsvToRgb([h, s, v]) {
	const sector = (((h % 1) + 1) % 1) * 6;
	const i = Math.floor(sector);
	const f = sector - i;
	const p = v * (1 - s);
	const q = v * (1 - s * f);
	const t = v * (1 - s * (1 - f));
	return [[v, q, p, p, t, v][i], [t, v, v, q, p, p][i], [p, p, t, v, v, q][i]];
}

/**
 * Hue along the shorter way round; a grey end (no hue) takes the other's hue.
 * @returns {[number, number, number]}
 */
function lerpHsv(a, b, t) {
	let ha = a[0];
	let hb = b[0];
	if (a[1] === 0) ha = hb;
	if (b[1] === 0) hb = ha;
	if (hb - ha > 0.5) ha += 1;
	else if (ha - hb > 0.5) hb += 1;
	return [ha + (hb - ha) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

export default {
	type: ColorInterpolatorType,
	build: buildNothing,
	valueType: 'SFColor',
	keyframes,
};
