// The octree's grids on the JavaScript side: its constants, node boxes and
// names. The bucketing, the sampling and the level orders are in
// ../wasm/kernels.c (what a node holds is explained there), called through
// ./kernels.js.

export const GRID_BITS = 7;
export const GRID = 1 << GRID_BITS; // cells per axis of a node's grid: spacing = size / 128
export const KEY_BITS = 17;

/** The box of a node of the root cube from its name ('r', 'r4', 'r47', …). */
export function nodeBox(cube, name) {
	const min = [cube.min[0], cube.min[1], cube.min[2]];
	let size = cube.size;
	for (let i = 1; i < name.length; i++) {
		size /= 2;
		const digit = name.charCodeAt(i) - 48;
		if (digit & 4) min[0] += size;
		if (digit & 2) min[1] += size;
		if (digit & 1) min[2] += size;
	}
	return { min, size };
}

/** The base-8 digits of a node prefix, most significant first. */
export function digits(prefix, length) {
	let s = '';
	for (let i = length - 1; i >= 0; i--) s += Math.floor(prefix / 8 ** i) % 8;
	return s;
}
