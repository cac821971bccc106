// The octree's sampling, on columns (no per-point objects).
//
// A node at depth d has the spacing s_d = cube / (GRID · 2^d) and holds one
// point in each occupied cell of its s_d grid (the point nearest the cell's
// centre); the other points go to its children. Because the grids of all
// depths nest (a cell of depth d is 8 cells of depth d + 1), a region of the
// root cube (a "bucket": one node's subtree) can be sampled on its own, for
// its own nodes and for its share of its ancestors' cells: this is what makes
// the build out-of-core (see ../README.md, "Design").
//
// Keys are Morton codes of KEY_BITS bits per axis (x the most significant bit
// of each triple, so that a key's leading 3-bit digits are Potree's child
// indices (x << 2) | (y << 1) | z), held exactly in float64 (51 bits).

export const GRID_BITS = 7;
export const GRID = 1 << GRID_BITS; // cells per axis of a node's grid: spacing = size / 128
export const KEY_BITS = 17;

const SPREAD_LOW = new Float64Array(1024);
const SPREAD_HIGH = new Float64Array(128);
for (let v = 0; v < 1024; v++) {
	let s = 0;
	for (let i = 0; i < 10; i++) if (v & (1 << i)) s += 8 ** i;
	SPREAD_LOW[v] = s;
}
for (let v = 0; v < 128; v++) {
	let s = 0;
	for (let i = 0; i < 7; i++) if (v & (1 << i)) s += 8 ** (i + 10);
	SPREAD_HIGH[v] = s;
}
const spread = (v) => SPREAD_LOW[v & 1023] + SPREAD_HIGH[v >>> 10];

/**
 * Morton keys of `count` points (or of `indices`) in the box [min, min + size)³, `bits` bits per axis.
 * @returns {Float64Array}
 */
export function mortonKeys(position, indices, count, min, size, bits = KEY_BITS) {
	const keys = new Float64Array(count);
	const cells = 2 ** bits;
	const f = cells / size;
	const top = cells - 1;
	const [x0, y0, z0] = min;
	for (let n = 0; n < count; n++) {
		const i = indices ? indices[n] : n;
		let ix = Math.floor((position[i * 3] - x0) * f);
		let iy = Math.floor((position[i * 3 + 1] - y0) * f);
		let iz = Math.floor((position[i * 3 + 2] - z0) * f);
		ix = ix < 0 ? 0 : ix > top ? top : ix;
		iy = iy < 0 ? 0 : iy > top ? top : iy;
		iz = iz < 0 ? 0 : iz > top ? top : iz;
		keys[n] = spread(ix) * 4 + spread(iy) * 2 + spread(iz);
	}
	return keys;
}

/**
 * LSD radix sort of integer keys below 2⁵⁵ held in float64: 11-bit digits,
 * passes whose digit is the same for every key skipped.
 * @param {Float64Array} keys  sorted in place
 * @param {Uint32Array} values  permuted with the keys
 */
export function radixSort(keys, values) {
	const n = keys.length;
	let k = keys;
	let v = values;
	let k2 = new Float64Array(n);
	let v2 = new Uint32Array(n);
	const counts = new Uint32Array(2048);
	for (let shift = 0; shift < 55; shift += 11) {
		const scale = 2 ** -shift;
		counts.fill(0);
		for (let i = 0; i < n; i++) counts[(k[i] * scale) & 2047]++;
		if (n === 0 || counts[(k[0] * scale) & 2047] === n) continue;
		let sum = 0;
		for (let d = 0; d < 2048; d++) {
			const c = counts[d];
			counts[d] = sum;
			sum += c;
		}
		for (let i = 0; i < n; i++) {
			const d = (k[i] * scale) & 2047;
			const at = counts[d]++;
			k2[at] = k[i];
			v2[at] = v[i];
		}
		[k, k2] = [k2, k];
		[v, v2] = [v2, v];
	}
	if (k !== keys) {
		keys.set(k);
		values.set(v);
	}
}

/** Positions of the points `indices`, relative to `min`, in that order. */
function relativePositions(position, indices, min) {
	const m = indices.length;
	const local = new Float64Array(m * 3);
	const x0 = min[0];
	const y0 = min[1];
	const z0 = min[2];
	for (let j = 0; j < m; j++) {
		const i = indices[j] * 3;
		local[j * 3] = position[i] - x0;
		local[j * 3 + 1] = position[i + 1] - y0;
		local[j * 3 + 2] = position[i + 2] - z0;
	}
	return local;
}

/** Squared distance of point j of `local` (coordinates relative to the box) from the centre of its cell, f = cells per axis / box size (in cell units). */
function localDistance(local, j, f) {
	const u = local[j * 3] * f;
	const v = local[j * 3 + 1] * f;
	const w = local[j * 3 + 2] * f;
	const a = u - Math.floor(u) - 0.5;
	const b = v - Math.floor(v) - 0.5;
	const c = w - Math.floor(w) - 0.5;
	return a * a + b * b + c * c;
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

/**
 * Samples the points of one bucket (the subtree of node `bucket`) into the
 * nodes of every depth: `emit(depth, name, indices, leaf)` is called once per
 * node and depth, with the indices of its points in Morton order; for depths
 * above the bucket, `name` is the ancestor's and the points are this
 * bucket's share of it. A node whose box holds at most `leafPoints` points
 * left (or at `maxDepth`, or where the keys run out of bits) takes all of
 * them and is a leaf.
 * @param {Float64Array} position
 * @param {number} count
 * @param {{ min: number[], size: number }} cube  the root cube
 * @param {string} bucket
 * @param {{ maxDepth: number, leafPoints: number }} limits
 * @param {(depth: number, name: string, indices: Uint32Array, leaf: boolean, keys?: Float64Array) => void} emit
 *   keys: the points' Morton keys in the bucket (sorted), for nodes of the bucket's subtree
 * @param {Float64Array} [sortedKeys]  the points' keys (bucketKeys), when the points are sorted by them
 *   already (see sortBucket: then every pass reads memory in order)
 */
export function sampleBucket(
	position,
	count,
	cube,
	bucket,
	{ maxDepth, leafPoints },
	emit,
	sortedKeys,
) {
	const P = bucket.length - 1;
	const box = nodeBox(cube, bucket);
	const keys = sortedKeys ?? mortonKeys(position, null, count, box.min, box.size);
	const alive = new Uint32Array(count);
	for (let i = 0; i < count; i++) alive[i] = i;
	if (!sortedKeys) radixSort(keys, alive);
	const aliveKeys = keys;
	let n = count;
	const taken = new Uint8Array(count);
	const selected = new Uint32Array(count);
	const cells = { alive, keys: aliveKeys, position, min: box.min, size: box.size, selected };
	// A bucket deeper than GRID_BITS lies inside one cell of the ancestors above depth P − GRID_BITS:
	// their points were taken out when the bucket was split off (worker.js, split).
	for (let d = Math.max(0, P - GRID_BITS); n > 0; d++) {
		const bits = GRID_BITS + d - P; // bits per axis of this depth's cells, relative to the bucket
		const last = d >= maxDepth || bits >= KEY_BITS;
		const scale = 2 ** -(3 * (KEY_BITS - bits));
		const f = 2 ** bits / box.size;
		let m = 0;
		if (d < P) {
			m = sampleCells(cells, scale, f, 0, n, 0);
			emit(d, bucket.slice(0, d + 1), indicesOf(alive, selected, 0, m), false);
		} else {
			const nodeScale = 2 ** -(3 * (KEY_BITS - (d - P)));
			for (let start = 0; start < n;) {
				const end = rangeEnd(aliveKeys, nodeScale, start, n);
				const from = m;
				const leaf = last || end - start <= leafPoints;
				if (leaf) for (let j = start; j < end; j++) selected[m++] = j;
				else m = sampleCells(cells, scale, f, start, end, m);
				const prefix = Math.floor(aliveKeys[start] * nodeScale);
				emit(
					d,
					bucket + digits(prefix, d - P),
					indicesOf(alive, selected, from, m),
					leaf,
					keysOf(aliveKeys, selected, from, m),
				);
				start = end;
			}
		}
		n = removeSelected(alive, aliveKeys, n, selected, m, taken);
	}
}

// sampleBucket's loops, each in a function of its own (V8 compiles small functions' loops far better).

/** The end of the run of keys from `start` that share key · scale's integer part. */
function rangeEnd(keys, scale, start, n) {
	const prefix = Math.floor(keys[start] * scale);
	let end = start + 1;
	while (end < n && Math.floor(keys[end] * scale) === prefix) end++;
	return end;
}

/**
 * One point per occupied cell (key · scale's integer part) of the alive points [start, end): the one
 * nearest the cell's centre (f = cells per axis / box size), into selected[m…]; returns the new m.
 */
function sampleCells({ alive, keys, position, min, selected }, scale, f, start, end, m) {
	const x0 = min[0];
	const y0 = min[1];
	const z0 = min[2];
	while (start < end) {
		const cell = Math.floor(keys[start] * scale);
		let best = start;
		let bestDistance = Infinity;
		let j = start;
		for (; j < end && Math.floor(keys[j] * scale) === cell; j++) {
			const i = alive[j] * 3;
			const u = (position[i] - x0) * f;
			const v = (position[i + 1] - y0) * f;
			const w = (position[i + 2] - z0) * f;
			const a = u - Math.floor(u) - 0.5;
			const b = v - Math.floor(v) - 0.5;
			const c = w - Math.floor(w) - 0.5;
			const distance = a * a + b * b + c * c;
			if (distance < bestDistance) {
				bestDistance = distance;
				best = j;
			}
		}
		selected[m++] = best;
		start = j;
	}
	return m;
}

function indicesOf(alive, selected, from, to) {
	const indices = new Uint32Array(to - from);
	for (let j = from; j < to; j++) indices[j - from] = alive[selected[j]];
	return indices;
}

function keysOf(keys, selected, from, to) {
	const out = new Float64Array(to - from);
	for (let j = from; j < to; j++) out[j - from] = keys[selected[j]];
	return out;
}

/** Removes the points selected[0…m) from the alive ones (kept in order); returns how many are left. */
function removeSelected(alive, keys, n, selected, m, taken) {
	for (let j = 0; j < m; j++) taken[selected[j]] = 1;
	let kept = 0;
	for (let j = 0; j < n; j++) {
		if (taken[j]) {
			taken[j] = 0;
			continue;
		}
		alive[kept] = alive[j];
		keys[kept] = keys[j];
		kept++;
	}
	return kept;
}

/** The Morton keys of a bucket's points over the bucket's box (sampleBucket's keys). */
export function bucketKeys(position, count, cube, bucket) {
	const box = nodeBox(cube, bucket);
	return mortonKeys(position, null, count, box.min, box.size);
}

/** The base-8 digits of a node prefix, most significant first. */
function digits(prefix, length) {
	let s = '';
	for (let i = length - 1; i >= 0; i--) s += Math.floor(prefix / 8 ** i) % 8;
	return s;
}

/**
 * Level order of a node's points: sub-level k keeps one point in each
 * occupied cell of a grid of 2^(k+1) cells per axis over the node's box (the
 * one nearest the cell's centre, unless the cell already has one from a
 * coarser sub-level), for k = 0 … levels − 1. Points left after the last
 * sub-level (closer together than its cells) join the last; sub-levels
 * after the last that holds a point are left out.
 *
 * The result is a permutation in two halves, so that a writer reads the
 * columns in the order of `source` (ascending when `indices` is: memory in
 * order) and writes each point to its place `target` in the node's file.
 * @param {Float64Array} position
 * @param {Uint32Array} indices  the node's points
 * @param {{ min: number[], size: number }} box
 * @param {number} levels  ≤ KEY_BITS
 * @param {Float64Array} [sortedKeys]  the points' keys of `levels` bits per axis over the box, when
 *   `indices` are sorted by them already (cells are then compared on these)
 * @returns {{ source: Uint32Array, target: Uint32Array, levelCounts: number[] }}
 *   point `source[j]` goes to place `target[j]` of the level order; cumulative counts per sub-level
 */
export function levelOrder(position, indices, box, levels, sortedKeys) {
	const m = indices.length;
	let keys;
	let sorted;
	if (sortedKeys) {
		// Already in Morton order: the node's keys are the low `levels` bits per axis of these.
		keys = sortedKeys;
		sorted = indices;
	} else {
		keys = mortonKeys(position, indices, m, box.min, box.size, levels);
		sorted = indices.slice();
		radixSort(keys, sorted);
	}
	// The node's points relative to its box, gathered once: every sub-level then reads them in order.
	const local = relativePositions(position, sorted, box.min);
	const level = new Uint8Array(m).fill(255);
	let left = m;
	for (let k = 0; k < levels && left > 0; k++) {
		const bits = k + 1;
		const scale = 2 ** -(3 * (levels - bits));
		const f = 2 ** bits / box.size;
		for (let start = 0; start < m;) {
			const cell = Math.floor(keys[start] * scale);
			let end = start;
			let covered = false;
			let best = -1;
			let bestDistance = Infinity;
			for (; end < m && Math.floor(keys[end] * scale) === cell; end++) {
				const l = level[end];
				if (l < k) covered = true;
				else if (!covered && l === 255) {
					const distance = localDistance(local, end, f);
					if (distance < bestDistance) {
						bestDistance = distance;
						best = end;
					}
				}
			}
			if (!covered && best >= 0) {
				level[best] = k;
				left--;
			}
			start = end;
		}
	}
	let used = 0; // sub-levels that hold points: the last is the finest needed
	const counts = new Array(levels).fill(0);
	for (let j = 0; j < m; j++) {
		if (level[j] === 255) level[j] = levels - 1;
		counts[level[j]]++;
		if (level[j] + 1 > used) used = level[j] + 1;
	}
	const starts = [];
	let sum = 0;
	const levelCounts = [];
	for (let k = 0; k < used; k++) {
		starts.push(sum);
		sum += counts[k];
		levelCounts.push(sum);
	}
	// slot[p]: the point (index into `sorted`) at place p.
	const slot = new Uint32Array(m);
	for (let j = 0; j < m; j++) slot[starts[level[j]]++] = j;
	// Within a sub-level, a fixed shuffle: a prefix that ends inside it is spread over the
	// whole node (in Morton order it would be one corner of it).
	let seed = 0x9e3779b9;
	for (let k = 0, from = 0; k < used; from = levelCounts[k++])
		for (let j = levelCounts[k] - 1; j > from; j--) {
			seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
			const r = from + (seed % (j - from + 1));
			const t = slot[j];
			slot[j] = slot[r];
			slot[r] = t;
		}
	const target = new Uint32Array(m);
	for (let p = 0; p < m; p++) target[slot[p]] = p;
	return { source: sorted, target, levelCounts };
}
