// Point clouds of the grid's sizes from one real survey, as BinaryGeometry data:
// Int16 coordinates quantised over the survey's bounding box and Uint8 sRGB
// colours. The thesis subsampled one survey to 10, 20, 50 and 100 %, so every
// size covers the same ground with a different density; here a smaller size is
// a random subset of the survey (kept in scan order, as a subsampler would
// leave it) and a larger one adds copies of it shifted by a random offset of up
// to half the mean point spacing. Everything is seeded: a size is the same
// points on every run.

/** The largest Int16 magnitude: X3DOM decodes Int16 as `position + size · v / 32767`. */
export const INT16_PRECISION = 32767;
// The data fill [−0.5, 0.5] of the box (size is the box's full extent, as X3DOM's
// bounding box reads it), so codes lie in [−16383, 16384] (−16383.5 rounds up).
const CODE_LIMIT = Math.ceil(INT16_PRECISION / 2);

/** A small, fast, seedable PRNG (mulberry32); returns floats in [0, 1). */
export function seededRandom(seed) {
	let state = seed >>> 0;
	return () => {
		state = (state + 0x6d2b79f5) >>> 0;
		let t = state;
		t = Math.imul(t ^ (t >>> 15), t | 1);
		t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
		return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
	};
}

/**
 * The axis-aligned box of xyz positions, and X3DOM's BinaryGeometry `position`
 * (its centre) and `size` (its extent).
 * @param {ArrayLike<number>} positions
 */
export function boundsOf(positions) {
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (let i = 0; i < positions.length; i += 3) {
		for (let k = 0; k < 3; k++) {
			const value = positions[i + k];
			if (value < min[k]) min[k] = value;
			if (value > max[k]) max[k] = value;
		}
	}
	const center = min.map((low, k) => (low + max[k]) / 2);
	// A flat axis still needs a non-zero size to divide by.
	const size = min.map((low, k) => Math.max(max[k] - low, 1e-9));
	return { min, max, center, size };
}

/** float64 positions to Int16 codes in the box: v = round((p − centre) / size · 32767). */
export function quantize(positions, { center, size }) {
	const codes = new Int16Array(positions.length);
	for (let i = 0; i < positions.length; i++) {
		const k = i % 3;
		const code = Math.round(((positions[i] - center[k]) / size[k]) * INT16_PRECISION);
		codes[i] = Math.max(-CODE_LIMIT, Math.min(CODE_LIMIT, code));
	}
	return codes;
}

/** Int16 codes back to positions, as X3DOM's shader does. */
export function dequantize(codes, { center, size }) {
	return Float64Array.from(
		codes,
		(code, i) => center[i % 3] + (size[i % 3] * code) / INT16_PRECISION,
	);
}

/** Mean horizontal point spacing: √(area of the box's xy extent / count). */
export function meanSpacing({ size }, count) {
	return Math.sqrt((size[0] * size[1]) / count);
}

/**
 * `count` points made from a survey's quantised points (see the top of the file).
 * @param {{ codes: Int16Array, colors: Uint8Array }} survey  3 codes and 3 bytes a point
 * @param {number} count
 * @param {{ seed?: number, jitter?: [number, number, number] }} options
 *   jitter: the largest shift of a copy along x, y, z, in Int16 codes
 * @returns {{ codes: Int16Array, colors: Uint8Array }}
 */
export function resampleSurvey(survey, count, { seed = 1, jitter = [0, 0, 0] } = {}) {
	const surveyCount = survey.codes.length / 3;
	const random = seededRandom(seed);
	const codes = new Int16Array(count * 3);
	const colors = new Uint8Array(count * 3);
	const fullCopies = Math.floor(count / surveyCount);
	let written = 0;
	const copy = (index, shifted) => {
		for (let k = 0; k < 3; k++) {
			const shift = shifted ? Math.round((random() * 2 - 1) * jitter[k]) : 0;
			const code = survey.codes[index * 3 + k] + shift;
			codes[written * 3 + k] = Math.max(-CODE_LIMIT, Math.min(CODE_LIMIT, code));
			colors[written * 3 + k] = survey.colors[index * 3 + k];
		}
		written++;
	};
	for (let c = 0; c < fullCopies; c++) {
		for (let i = 0; i < surveyCount; i++) copy(i, c > 0);
	}
	for (const index of randomSubset(surveyCount, count - written, random))
		copy(index, fullCopies > 0);
	return { codes, colors };
}

/** `k` distinct indices out of `n`, ascending (a partial Fisher–Yates shuffle). */
export function randomSubset(n, k, random) {
	if (k >= n) return Array.from({ length: n }, (_, i) => i);
	const indices = Uint32Array.from({ length: n }, (_, i) => i);
	for (let i = 0; i < k; i++) {
		const j = i + Math.floor(random() * (n - i));
		const swap = indices[i];
		indices[i] = indices[j];
		indices[j] = swap;
	}
	return indices.subarray(0, k).sort();
}
