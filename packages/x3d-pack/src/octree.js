// The octree's grids on the JavaScript side: its constants, node boxes and
// names, and the cell keys that send points to buckets. The sampling and the
// level orders are in ../wasm/kernels.c (what a node holds is explained
// there), called through ./kernels.js.

export const GRID_BITS = 7;
export const GRID = 1 << GRID_BITS; // cells per axis of a node's grid: spacing = size / 128
export const KEY_BITS = 17;

const SPREAD_CELL = new Uint32Array(128); // 7 bits, each moved to every third bit
for (let v = 0; v < 128; v++) {
	let s = 0;
	for (let i = 0; i < 7; i++) if (v & (1 << i)) s |= 1 << (3 * i);
	SPREAD_CELL[v] = s;
}

/**
 * Integer Morton keys (`bits` ≤ 7 per axis: below 2²¹) of the points `indices` in the box
 * [min, min + size)³: mortonKeys' cells, for sorting points into buckets.
 * @returns {Uint32Array}
 */
export function cellKeys(position, indices, min, size, bits) {
	const count = indices.length;
	const keys = new Uint32Array(count);
	const cells = 2 ** bits;
	const f = cells / size;
	const top = cells - 1;
	const x0 = min[0];
	const y0 = min[1];
	const z0 = min[2];
	for (let n = 0; n < count; n++) {
		const i = indices[n] * 3;
		let ix = Math.floor((position[i] - x0) * f);
		let iy = Math.floor((position[i + 1] - y0) * f);
		let iz = Math.floor((position[i + 2] - z0) * f);
		ix = ix < 0 ? 0 : ix > top ? top : ix;
		iy = iy < 0 ? 0 : iy > top ? top : iy;
		iz = iz < 0 ? 0 : iz > top ? top : iz;
		keys[n] = (SPREAD_CELL[ix] << 2) | (SPREAD_CELL[iy] << 1) | SPREAD_CELL[iz];
	}
	return keys;
}

/**
 * Stable counting sort of `values` by integer `keys` below 2^bits (bits ≤ 24), in digits of at
 * most 12 bits (one pass up to 4096 buckets): both arrays sorted in place.
 * @param {Uint32Array} keys
 * @param {Uint32Array} values
 * @param {number} bits
 */
export function sortByCell(keys, values, bits) {
	const n = keys.length;
	const passes = Math.max(1, Math.ceil(bits / 12));
	const digit = Math.ceil(bits / passes);
	const counts = new Uint32Array(1 << digit);
	let k = keys;
	let v = values;
	let k2 = new Uint32Array(n);
	let v2 = new Uint32Array(n);
	for (let p = 0, shift = 0; p < passes; p++, shift += digit) {
		if (!countDigits(k, shift, counts)) continue;
		scatterDigits(k, v, k2, v2, shift, counts);
		[k, k2] = [k2, k];
		[v, v2] = [v2, v];
	}
	if (k !== keys) {
		keys.set(k);
		values.set(v);
	}
}

/** Counts of each digit (keys >>> shift, masked to the counts' size) as start offsets; false when every key has the same digit. */
function countDigits(keys, shift, counts) {
	const mask = counts.length - 1;
	const n = keys.length;
	counts.fill(0);
	for (let i = 0; i < n; i++) counts[(keys[i] >>> shift) & mask]++;
	if (n === 0 || counts[(keys[0] >>> shift) & mask] === n) return false;
	let sum = 0;
	for (let d = 0; d <= mask; d++) {
		const c = counts[d];
		counts[d] = sum;
		sum += c;
	}
	return true;
}

function scatterDigits(k, v, k2, v2, shift, counts) {
	const mask = counts.length - 1;
	for (let i = 0; i < k.length; i++) {
		const key = k[i];
		const at = counts[(key >>> shift) & mask]++;
		k2[at] = key;
		v2[at] = v[i];
	}
}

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
