// Summaries of frame samples. Quantiles interpolate linearly between order
// statistics (Hyndman & Fan type 7, numpy's and R's default).

/** The q-quantile (0 ≤ q ≤ 1) of already sorted numbers. */
export function quantileSorted(sorted, q) {
	if (sorted.length === 0) return NaN;
	const position = (sorted.length - 1) * q;
	const below = Math.floor(position);
	const above = Math.min(below + 1, sorted.length - 1);
	return sorted[below] + (sorted[above] - sorted[below]) * (position - below);
}

export function sortedCopy(values) {
	return Float64Array.from(values).sort();
}

export function median(values) {
	return quantileSorted(sortedCopy(values), 0.5);
}

/** { n, median, p10, p90, mean, min, max } of a list of numbers (NaN fields when empty). */
export function summarize(values) {
	const sorted = sortedCopy(values);
	let sum = 0;
	for (const value of sorted) sum += value;
	return {
		n: sorted.length,
		median: quantileSorted(sorted, 0.5),
		p10: quantileSorted(sorted, 0.1),
		p90: quantileSorted(sorted, 0.9),
		mean: sorted.length ? sum / sorted.length : NaN,
		min: sorted.length ? sorted[0] : NaN,
		max: sorted.length ? sorted[sorted.length - 1] : NaN,
	};
}

/**
 * Min–max normalisation to [0, 1], as the thesis scales every variable before its
 * OLS and ANOVA. A constant column maps to zeros (and has no information).
 * @returns {{ values: Float64Array, min: number, max: number }}
 */
export function minMaxNormalize(values) {
	let min = Infinity;
	let max = -Infinity;
	for (const value of values) {
		if (value < min) min = value;
		if (value > max) max = value;
	}
	const range = max - min;
	const normalized = Float64Array.from(values, (value) => (range > 0 ? (value - min) / range : 0));
	return { values: normalized, min, max };
}
