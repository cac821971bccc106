// The test's oracle for x3d-pack's WebAssembly kernels (packages/x3d-pack/wasm/kernels.c): the
// JavaScript implementation x3d-pack built its octrees with before them (src/octree.js at
// 243bf56, which wrote, byte for byte, the same output), kept here unchanged but for this
// header, and but for the parts x3d-pack still has in JavaScript (constants, node boxes and
// names), which it imports; at the end, the decode pass's bucketing (worker.js and octree.js at
// 8b7f8ac, bucketize and cellKeys), for bucket_rows. It holds keys in float64 and takes their digits by
// multiplying, where the kernels hold integers: two implementations of one algorithm, for
// test/node/pack-kernels.test.js to hold to the same result, point for point.
//
// The octree's sampling, on columns (no per-point objects).
//
// A node at depth d has the spacing s_d = cube / (GRID · 2^d) and holds one
// point in each occupied cell of its s_d grid (the cell's point of lowest
// pointRank, see below); the other points go to its children. Because the grids of all
// depths nest (a cell of depth d is 8 cells of depth d + 1), a region of the
// root cube (a "bucket": one node's subtree) can be sampled on its own, for
// its own nodes and for its share of its ancestors' cells: this is what makes
// the build out-of-core (see ../README.md, "Design").
//
// Keys are Morton codes of KEY_BITS bits per axis (x the most significant bit
// of each triple, so that a key's leading 3-bit digits are Potree's child
// indices (x << 2) | (y << 1) | z), held exactly in float64 (51 bits).

import { scratch } from '../../packages/x3d-pack/src/scratch.js';
import { GRID_BITS, KEY_BITS, digits, nodeBox } from '../../packages/x3d-pack/src/octree.js';

export { GRID_BITS, KEY_BITS, nodeBox };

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
export function mortonKeys(
	position,
	indices,
	count,
	min,
	size,
	bits = KEY_BITS,
	keys = new Float64Array(count),
) {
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
 * LSD radix sort of integer keys below 2⁵² held in float64: four 13-bit digits, their
 * counts taken in one pass, passes whose digit is the same for every key skipped.
 * @param {Float64Array} keys  sorted in place
 * @param {Uint32Array} values  permuted with the keys
 */
export function radixSort(keys, values) {
	const n = keys.length;
	if (n === 0) return;
	const counts = new Uint32Array(4 * DIGIT_SIZE);
	countAllDigits(keys, counts);
	let k = keys;
	let v = values;
	let k2 = null;
	let v2 = null;
	for (let pass = 0; pass < 4; pass++) {
		const scale = 2 ** -(DIGIT_BITS * pass);
		const digitCounts = counts.subarray(pass * DIGIT_SIZE, (pass + 1) * DIGIT_SIZE);
		if (digitCounts[(k[0] * scale) & DIGIT_MASK] === n) continue;
		toOffsets(digitCounts);
		k2 ??= scratch('radix keys', Float64Array, n);
		v2 ??= scratch('radix values', Uint32Array, n);
		scatterByDigit(k, v, k2, v2, scale, digitCounts);
		[k, k2] = [k2, k];
		[v, v2] = [v2, v];
	}
	if (k !== keys) {
		keys.set(k);
		values.set(v);
	}
}

const DIGIT_BITS = 13;
const DIGIT_SIZE = 1 << DIGIT_BITS;
const DIGIT_MASK = DIGIT_SIZE - 1;

// radixSort's loops, each in a function of its own (V8 compiles small functions' loops far better).

function countAllDigits(keys, counts) {
	const s1 = 2 ** -DIGIT_BITS;
	const s2 = 2 ** -(2 * DIGIT_BITS);
	const s3 = 2 ** -(3 * DIGIT_BITS);
	for (let i = 0; i < keys.length; i++) {
		const key = keys[i];
		counts[key & DIGIT_MASK]++;
		counts[DIGIT_SIZE + ((key * s1) & DIGIT_MASK)]++;
		counts[2 * DIGIT_SIZE + ((key * s2) & DIGIT_MASK)]++;
		counts[3 * DIGIT_SIZE + ((key * s3) & DIGIT_MASK)]++;
	}
}

function toOffsets(counts) {
	let sum = 0;
	for (let d = 0; d < counts.length; d++) {
		const c = counts[d];
		counts[d] = sum;
		sum += c;
	}
}

function scatterByDigit(k, v, k2, v2, scale, offsets) {
	for (let i = 0; i < k.length; i++) {
		const key = k[i];
		const at = offsets[(key * scale) & DIGIT_MASK]++;
		k2[at] = key;
		v2[at] = v[i];
	}
}

const RANK_F64 = new Float64Array(3);
const RANK_U32 = new Uint32Array(RANK_F64.buffer);

/**
 * Which point a cell keeps, in every grid of the build (a node's cells, a level order's
 * sub-levels, a deep bucket's cut): the one of lowest rank, a fixed hash of its coordinates
 * (the first of equals). A pseudo-random point per cell is a jittered grid: the point nearest
 * each cell's centre, as Entwine keeps, makes the coarse levels lattices, which alias into
 * stripes seen at a grazing angle. The lowest rank of a cell is the lowest of the sub-cell it
 * lies in, so the choices of all depths agree.
 */
export function pointRank(x, y, z) {
	RANK_F64[0] = x;
	RANK_F64[1] = y;
	RANK_F64[2] = z;
	let h = 0x811c9dc5;
	for (let w = 0; w < 6; w++) h = Math.imul(h ^ RANK_U32[w], 0x01000193);
	h ^= h >>> 16;
	h = Math.imul(h, 0x85ebca6b);
	h ^= h >>> 13;
	h = Math.imul(h, 0xc2b2ae35);
	h ^= h >>> 16;
	return h >>> 0;
}

/** The pointRank of each of the `count` points of `position`, hashed once per build task. */
export function pointRanks(position, count) {
	const ranks = new Uint32Array(count);
	for (let i = 0; i < count; i++)
		ranks[i] = pointRank(position[i * 3], position[i * 3 + 1], position[i * 3 + 2]);
	return ranks;
}

/** The ranks of the points `indices`, in their order: taken from `ranks` (all points'), or hashed. */
function ranksAt(position, indices, ranks) {
	const out = new Uint32Array(indices.length);
	if (ranks) for (let j = 0; j < indices.length; j++) out[j] = ranks[indices[j]];
	else
		for (let j = 0; j < indices.length; j++) {
			const i = indices[j] * 3;
			out[j] = pointRank(position[i], position[i + 1], position[i + 2]);
		}
	return out;
}

/**
 * Samples the points of one bucket (the subtree of node `bucket`) into the
 * nodes of every depth: `emit(depth, name, indices, leaf)` is called once per
 * node and depth, with the indices of its points in Morton order; for depths
 * above the bucket, `name` is the ancestor's and the points are this
 * bucket's share of it. A node whose box holds at most `leafPoints` points
 * left (or at `maxDepth`, or where the keys run out of bits) takes all of
 * them and is a leaf; an inner node keeps all the points of an octant whose
 * child would hold fewer than `minChildPoints` (its sample of them and the
 * rest). `whole`: the node keeps points finer than its grid (a leaf, or an
 * octant kept).
 * @param {Float64Array} position
 * @param {number} count
 * @param {{ min: number[], size: number }} cube  the root cube
 * @param {string} bucket
 * @param {{ maxDepth: number, leafPoints: number, minChildPoints: number }} limits
 * @param {(depth: number, name: string, indices: Uint32Array, whole: boolean, keys?: Float64Array) => void} emit
 *   keys: the points' Morton keys in the bucket (sorted), for nodes of the bucket's subtree
 * @param {Float64Array} [sortedKeys]  the points' keys (bucketKeys), when the points are sorted by them
 *   already (see sortBucket: then every pass reads memory in order)
 * @param {Uint32Array} [ranks]  the points' pointRanks (computed here when not given)
 */
export function sampleBucket(
	position,
	count,
	cube,
	bucket,
	{ maxDepth, leafPoints, minChildPoints },
	emit,
	sortedKeys,
	ranks = pointRanks(position, count),
) {
	const P = bucket.length - 1;
	const box = nodeBox(cube, bucket);
	const keys = sortedKeys ?? mortonKeys(position, null, count, box.min, box.size);
	const alive = scratch('alive', Uint32Array, count);
	for (let i = 0; i < count; i++) alive[i] = i;
	if (!sortedKeys) radixSort(keys, alive);
	const aliveKeys = keys;
	let n = count;
	const taken = scratch('taken', Uint8Array, count).fill(0);
	const selected = scratch('selected', Uint32Array, count);
	const cells = { alive, keys: aliveKeys, ranks, selected };
	// A bucket deeper than GRID_BITS lies inside one cell of the ancestors above depth P − GRID_BITS:
	// their points were taken out when the bucket was split off (worker.js, split).
	for (let d = Math.max(0, P - GRID_BITS); n > 0; d++) {
		const bits = GRID_BITS + d - P; // bits per axis of this depth's cells, relative to the bucket
		const last = d >= maxDepth || bits >= KEY_BITS;
		const scale = 2 ** -(3 * (KEY_BITS - bits));
		let m = 0;
		if (d < P) {
			m = sampleCells(cells, scale, 0, n, 0);
			emit(d, bucket.slice(0, d + 1), indicesOf(alive, selected, 0, m), false);
		} else {
			const nodeScale = 2 ** -(3 * (KEY_BITS - (d - P)));
			for (let start = 0; start < n;) {
				const end = rangeEnd(aliveKeys, nodeScale, start, n);
				const from = m;
				const leaf = last || end - start <= leafPoints;
				let whole = leaf;
				if (leaf) for (let j = start; j < end; j++) selected[m++] = j;
				else
					for (let octant = start; octant < end;) {
						const octantEnd = rangeEnd(aliveKeys, nodeScale * 8, octant, end);
						const sampled = sampleCells(cells, scale, octant, octantEnd, m) - m;
						const rest = octantEnd - octant - sampled;
						if (rest > 0 && rest < minChildPoints) {
							for (let j = octant; j < octantEnd; j++) selected[m++] = j;
							whole = true;
						} else m += sampled;
						octant = octantEnd;
					}
				const prefix = Math.floor(aliveKeys[start] * nodeScale);
				emit(
					d,
					bucket + digits(prefix, d - P),
					indicesOf(alive, selected, from, m),
					whole,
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
 * of lowest pointRank, into selected[m…]; returns the new m.
 */
function sampleCells({ alive, keys, ranks, selected }, scale, start, end, m) {
	while (start < end) {
		const cell = Math.floor(keys[start] * scale);
		let best = start;
		let bestRank = Infinity;
		let j = start;
		for (; j < end && Math.floor(keys[j] * scale) === cell; j++) {
			const rank = ranks[alive[j]];
			if (rank < bestRank) {
				bestRank = rank;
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
	const keys = scratch('bucket keys', Float64Array, count);
	return mortonKeys(position, null, count, box.min, box.size, KEY_BITS, keys);
}

/**
 * levelOrder's sub-levels, cell by cell (depth first: a cell's points are then in cache for its
 * sub-cells, and a cell of one point ends there): a cell of sub-level k that holds no point of a
 * coarser sub-level gets its point of lowest rank (the first of equals); it holds at most one
 * such point (the finer cell of a point already placed is covered), which is all a sub-cell needs to
 * know. Fills `level` (255: no sub-level up to `levels` − 1).
 */
function assignLevels(keys, ranks, levels, level) {
	const stack = new Int32Array(4 * 8 * (levels + 1)); // start, end, sub-level, coarser point (−1: none)
	// Per sub-level k: key · scales[k] is the cell (2 ** x with a variable x is a call: taken once here).
	const scales = new Float64Array(levels);
	for (let k = 0; k < levels; k++) scales[k] = 2 ** -(3 * (levels - (k + 1)));
	let top = 0;
	// The node itself is sub-level −1: its cells of sub-level 0 first.
	for (let from = 0; from < keys.length;) {
		const to = rangeEnd(keys, scales[0], from, keys.length);
		stack[top++] = from;
		stack[top++] = to;
		stack[top++] = 0;
		stack[top++] = -1;
		from = to;
	}
	while (top > 0) {
		const q = stack[--top];
		const k = stack[--top];
		const end = stack[--top];
		const start = stack[--top];
		if (end - start === 1) {
			if (q < 0) level[start] = k;
			continue;
		}
		let p = q;
		if (p < 0) {
			p = lowestRank(ranks, start, end);
			level[p] = k;
		}
		if (k + 1 >= levels) continue;
		const scale = scales[k + 1];
		for (let from = start; from < end;) {
			const to = rangeEnd(keys, scale, from, end);
			stack[top++] = from;
			stack[top++] = to;
			stack[top++] = k + 1;
			stack[top++] = p >= from && p < to ? p : -1;
			from = to;
		}
	}
}

/** The point of ranks[start…end) of lowest rank; the first of equals. */
function lowestRank(ranks, start, end) {
	let best = start;
	for (let j = start + 1; j < end; j++) if (ranks[j] < ranks[best]) best = j;
	return best;
}

/**
 * Fisher–Yates shuffle of slot[from…to) by an LCG from `seed`; returns the seed after it. The
 * place is ⌊seed · n / 2³²⌋ (kernels.c's, since 8b7f8ac's seed % n): exact in float64 for the
 * sub-levels of under 2²¹ points the tests use.
 */
function shuffleRange(slot, from, to, seed) {
	for (let j = to - 1; j > from; j--) {
		seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
		const n = j - from + 1;
		if (n >= 2 ** 21) throw new Error('octree-reference: a sub-level too large to shuffle exactly');
		const r = from + Math.floor((seed * n) / 2 ** 32);
		const t = slot[j];
		slot[j] = slot[r];
		slot[r] = t;
	}
	return seed;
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
 * @param {Uint32Array} [ranks]  the pointRanks of all points of `position` (computed for the node's
 *   points when not given)
 * @returns {{ source: Uint32Array, target: Uint32Array, levelCounts: number[] }}
 *   point `source[j]` goes to place `target[j]` of the level order; cumulative counts per sub-level
 */
export function levelOrder(position, indices, box, levels, sortedKeys, ranks) {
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
	// The node's ranks, gathered once: every sub-level then reads them in order.
	const nodeRanks = ranksAt(position, sorted, ranks);
	const level = new Uint8Array(m).fill(255);
	assignLevels(keys, nodeRanks, levels, level);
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
		seed = shuffleRange(slot, from, levelCounts[k], seed);
	const target = new Uint32Array(m);
	for (let p = 0; p < m; p++) target[slot[p]] = p;
	return { source: sorted, target, levelCounts };
}

/**
 * The decode pass's bucketing (worker.js, bucketize, at 8b7f8ac): the order in which the rows
 * go to the buckets of `bits` levels below the box (0: one bucket), each run of one key, and
 * `exclude` (≥ 0) left out, the last row taking its place.
 * @returns {{ order: number[], runs: { key: number, end: number }[] }}
 */
export function bucketOrder(positions, box, bits, exclude = -1) {
	const n = positions.length / 3;
	const order = Array.from({ length: n }, (_, i) => i);
	if (exclude >= 0) {
		order[exclude] = n - 1;
		order.pop();
	}
	if (bits === 0) return { order, runs: order.length ? [{ key: 0, end: order.length }] : [] };
	const cells = 2 ** bits;
	const f = cells / box.size;
	const cell = (p, min) => Math.min(cells - 1, Math.max(0, Math.floor((p - min) * f)));
	const keyOf = (i) => {
		let key = 0;
		const [x, y, z] = [0, 1, 2].map((k) => cell(positions[i * 3 + k], box.min[k]));
		for (let b = bits - 1; b >= 0; b--)
			key = key * 8 + (((x >> b) & 1) << 2) + (((y >> b) & 1) << 1) + ((z >> b) & 1);
		return key;
	};
	const keyed = order.map((i) => ({ i, key: keyOf(i) }));
	keyed.sort((a, b) => a.key - b.key); // stable
	const runs = [];
	keyed.forEach(({ key }, j) => {
		if (j + 1 === keyed.length || keyed[j + 1].key !== key) runs.push({ key, end: j + 1 });
	});
	return { order: keyed.map((k) => k.i), runs };
}
