// x3d-pack's octree build, compiled to WebAssembly (build.sh; the output,
// src/kernels.wasm, is committed, and CI checks that it is this file's):
// the decode pass's bucketing, the sorting, sampling and level orders of a
// bucket, and a node's columns (its rows into level order, positions and
// their quantisation, value columns, colours). src/kernels.js calls it.
//
// A node at depth d has the spacing s_d = cube / (GRID · 2^d) and holds one
// point in each occupied cell of its s_d grid (the cell's point of lowest
// rank, see point_rank); the other points go to its children. Because the
// grids of all depths nest (a cell of depth d is 8 cells of depth d + 1), a
// region of the root cube (a "bucket": one node's subtree) can be sampled on
// its own, for its own nodes and for its share of its ancestors' cells: this
// is what makes the build out-of-core (see ../README.md, "Design").
//
// Keys are Morton codes of up to KEY_BITS bits per axis (x the most
// significant bit of each triple, so that a key's leading 3-bit digits are
// Potree's child indices (x << 2) | (y << 1) | z), below 2^51.
//
// Why WebAssembly: the same loops in JavaScript held keys in float64 (the
// only exact integers beyond 32 bits that typed arrays give) and took their
// digits by multiplying; here they are integers, and the build pass takes a
// little over half its former time (../README.md, "Numbers").
//
// Tests: test/node/pack-kernels.test.js and pack-rows.test.js hold these
// kernels to the JavaScript implementation they replaced
// (test/support/octree-reference.js), point for point, on buckets of every
// kind; the round trips check a node's columns against laspy's reading.
//
// V8 compiles a select of two doubles (c ? a : b) to a branch: where c is
// random, compute with the comparison's bits instead (round_half_up).
//
// Memory: JavaScript lays out every array of a task in one region (arena)
// before the task, so nothing grows the memory while JavaScript holds views
// of it.

#include <stdint.h>

typedef uint64_t u64;
typedef uint32_t u32;
typedef int32_t i32;
typedef uint16_t u16;
typedef uint8_t u8;

#define EXPORT(name) __attribute__((export_name(#name)))

enum { GRID_BITS = 7, KEY_BITS = 17, DIGIT_BITS = 13, DIGIT_SIZE = 1 << DIGIT_BITS };

extern unsigned char __heap_base;

/** The region's start, with at least `bytes` of memory after it (0: the memory cannot grow). */
EXPORT(arena) u32 arena(u32 bytes) {
	uintptr_t base = ((uintptr_t)&__heap_base + 15) & ~(uintptr_t)15;
	u64 need = (u64)base + bytes;
	u64 have = (u64)__builtin_wasm_memory_size(0) << 16;
	if (need > have && __builtin_wasm_memory_grow(0, (need - have + 65535) >> 16) == (uintptr_t)-1)
		return 0;
	return (u32)base;
}

/** The low 21 bits of v (keys use up to KEY_BITS), each moved to every third bit (bit i to 3i). */
static inline u64 spread(u64 v) {
	v &= 0x1fffff;
	v = (v | v << 32) & 0x1f00000000ffffULL;
	v = (v | v << 16) & 0x1f0000ff0000ffULL;
	v = (v | v << 8) & 0x100f00f00f00f00fULL;
	v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
	v = (v | v << 2) & 0x1249249249249249ULL;
	return v;
}

/** The low 7 bits of v, each moved to every third bit: spread's for the partitions' keys. */
static inline u32 spread7(u32 v) {
	v &= 0x7f;
	v = (v | v << 8) & 0x0f00f;
	v = (v | v << 4) & 0xc30c3;
	v = (v | v << 2) & 0x249249;
	return v;
}

static inline u64 cell(double p, double min, double f, double top) {
	double c = __builtin_floor((p - min) * f);
	return (u64)(c < 0 ? 0 : c > top ? top : c);
}

/**
 * Morton keys of the x y z triples p over [min, min + size)³, `bits` ≤ KEY_BITS per axis (x the
 * most significant bit of each triple: a key's leading 3-bit digits are Potree's child indices).
 */
static void morton_keys(const double *p, u32 n, double x0, double y0, double z0, double size,
						u32 bits, u64 *keys) {
	const double cells = (double)(1 << bits);
	const double f = cells / size;
	const double top = cells - 1;
	for (u32 i = 0; i < n; i++, p += 3)
		keys[i] = spread(cell(p[0], x0, f, top)) << 2 | spread(cell(p[1], y0, f, top)) << 1 |
				  spread(cell(p[2], z0, f, top));
}

static u32 counts[4 * DIGIT_SIZE];

/**
 * A stable LSD radix sort of `keys` (below 2^bits, bits ≤ 52) and `values` in place: 13-bit
 * digits, as many as `bits` needs (a bucketing's keys: one or two), counted in one pass; a pass
 * whose digit is the same for every key is skipped. k2 and v2 hold n each.
 */
static void radix_sort(u64 *keys, u32 *values, u64 *k2, u32 *v2, u32 n, u32 bits) {
	if (n == 0) return;
	const u32 passes = (bits + DIGIT_BITS - 1) / DIGIT_BITS;
	const u32 counted = passes <= 2 ? 2 : 4; // digits counted: two loops, not one per count
	for (u32 i = 0; i < counted * DIGIT_SIZE; i++) counts[i] = 0;
	if (counted == 2)
		for (u32 i = 0; i < n; i++) {
			u64 key = keys[i];
			counts[key & (DIGIT_SIZE - 1)]++;
			counts[DIGIT_SIZE + ((key >> DIGIT_BITS) & (DIGIT_SIZE - 1))]++;
		}
	else
		for (u32 i = 0; i < n; i++) {
			u64 key = keys[i];
			counts[key & (DIGIT_SIZE - 1)]++;
			counts[DIGIT_SIZE + ((key >> DIGIT_BITS) & (DIGIT_SIZE - 1))]++;
			counts[2 * DIGIT_SIZE + ((key >> (2 * DIGIT_BITS)) & (DIGIT_SIZE - 1))]++;
			counts[3 * DIGIT_SIZE + ((key >> (3 * DIGIT_BITS)) & (DIGIT_SIZE - 1))]++;
		}
	u64 *k = keys;
	u32 *v = values;
	for (u32 pass = 0; pass < passes; pass++) {
		u32 *c = counts + pass * DIGIT_SIZE;
		u32 shift = pass * DIGIT_BITS;
		if (c[(k[0] >> shift) & (DIGIT_SIZE - 1)] == n) continue;
		for (u32 d = 0, sum = 0; d < DIGIT_SIZE; d++) {
			u32 t = c[d];
			c[d] = sum;
			sum += t;
		}
		for (u32 i = 0; i < n; i++) {
			u64 key = k[i];
			u32 at = c[(key >> shift) & (DIGIT_SIZE - 1)]++;
			k2[at] = key;
			v2[at] = v[i];
		}
		u64 *tk = k;
		k = k2;
		k2 = tk;
		u32 *tv = v;
		v = v2;
		v2 = tv;
	}
	if (k != keys)
		for (u32 i = 0; i < n; i++) {
			keys[i] = k[i];
			values[i] = v[i];
		}
}

/** to's rows j = from's rows order[j], rows of `words` 32-bit words. */
EXPORT(gather) void gather(const u32 *from, u32 *to, const u32 *order, u32 n, u32 words) {
	for (u32 j = 0; j < n; j++, to += words) {
		const u32 *row = from + (u64)order[j] * words;
		for (u32 k = 0; k < words; k++) to[k] = row[k];
	}
}

/**
 * Which point a cell keeps, in every grid of the build (a node's cells, a level order's
 * sub-levels, a deep bucket's cut): the one of lowest rank, a fixed hash of its coordinates (the
 * first of equals): FNV-1a over the six 32-bit words of the triple at p, then a mix. A
 * pseudo-random point per cell is a jittered grid: the point nearest each cell's centre, as
 * Entwine keeps, makes the coarse levels lattices, which alias into stripes seen at a grazing
 * angle. The lowest rank of a cell is the lowest of the sub-cell it lies in, so the choices of
 * all depths agree.
 */
static inline u32 point_rank(const double *p) {
	const u32 *w = (const u32 *)p;
	u32 h = 0x811c9dc5u;
	for (u32 k = 0; k < 6; k++) h = (h ^ w[k]) * 0x01000193u;
	h ^= h >> 16;
	h *= 0x85ebca6bu;
	h ^= h >> 13;
	h *= 0xc2b2ae35u;
	h ^= h >> 16;
	return h;
}

EXPORT(point_ranks) void point_ranks(const double *p, u32 n, u32 *ranks) {
	for (u32 i = 0; i < n; i++) ranks[i] = point_rank(p + 3 * (u64)i);
}

/** The end of the run of keys from `start` that share key >> shift. */
static inline u32 range_end(const u64 *keys, u32 shift, u32 start, u32 end) {
	u64 prefix = keys[start] >> shift;
	u32 j = start + 1;
	while (j < end && keys[j] >> shift == prefix) j++;
	return j;
}

/**
 * One point per occupied cell (key >> shift) of the alive points [start, end): the one of lowest
 * rank, into selected[m…]; returns the new m. With `taken`, points marked there are left out
 * (the ancestors' depths, which take few points, mark them instead of removing them each time),
 * and a cell whose points are all taken holds none.
 */
static inline u32 sample_cells(const u32 *alive, const u64 *keys, const u32 *ranks, const u8 *taken,
							   u32 *selected, u32 shift, u32 start, u32 end, u32 m) {
	while (start < end) {
		u64 c = keys[start] >> shift;
		u32 best = start;
		u64 bestRank = UINT64_MAX;
		u32 j = start;
		for (; j < end && keys[j] >> shift == c; j++) {
			if (taken && taken[j]) continue;
			u32 rank = ranks[alive[j]];
			if (rank < bestRank) {
				bestRank = rank;
				best = j;
			}
		}
		if (bestRank != UINT64_MAX) selected[m++] = best;
		start = j;
	}
	return m;
}

/**
 * Removes the points selected[0…m) and those already marked in `taken` from the alive ones of
 * [start, end) (kept in order, the marks cleared); returns where the points left end.
 */
static u32 remove_selected(u32 *alive, u64 *keys, u32 start, u32 end, const u32 *selected, u32 m,
						   u8 *taken) {
	for (u32 j = 0; j < m; j++) taken[selected[j]] = 1;
	u32 kept = start;
	for (u32 j = start; j < end; j++) {
		alive[kept] = alive[j];
		keys[kept] = keys[j];
		kept += 1u - taken[j];
		taken[j] = 0;
	}
	return kept;
}

/**
 * A node's sub-levels: a cell of sub-level k that holds no point of a coarser sub-level gets its
 * point of lowest rank (the first of equals). A cell's coarser point, when it has one, is its
 * point of lowest rank (it was the lowest of a larger cell), so a point's sub-level is the first
 * k at which it is the lowest of its cell: one pass over the points in Morton order finds it,
 * keeping each sub-level's open cell's lowest point and closing the cells a key leaves. Fills
 * `level` (255: no sub-level up to `levels` − 1).
 */
static void assign_levels(const u64 *keys, const u32 *ranks, u32 levels, u8 *level, u32 m) {
	if (m == 0 || levels == 0) return;
	u32 best[KEY_BITS + 1];
	u32 bestRank[KEY_BITS + 1];
	for (u32 k = 0; k < levels; k++) {
		best[k] = 0;
		bestRank[k] = ranks[0];
	}
	for (u32 j = 1; j < m; j++) {
		const u64 diff = keys[j] ^ keys[j - 1];
		// The cell of sub-level k (key >> 3 · (levels − 1 − k)) changes where diff has a bit there.
		u32 open = levels;
		if (diff) {
			const i32 k0 = (i32)levels - 1 - (i32)((63 - (u32)__builtin_clzll(diff)) / 3);
			open = k0 < 0 ? 0 : (u32)k0;
		}
		const u32 rank = ranks[j];
		for (u32 k = 0; k < open; k++)
			if (rank < bestRank[k]) {
				bestRank[k] = rank;
				best[k] = j;
			}
		for (u32 k = open; k < levels; k++) {
			if (level[best[k]] > k) level[best[k]] = (u8)k;
			best[k] = j;
			bestRank[k] = rank;
		}
	}
	for (u32 k = 0; k < levels; k++)
		if (level[best[k]] > k) level[best[k]] = (u8)k;
}

/**
 * Fisher–Yates shuffle of slot[from…to) by an LCG from `seed`; returns the seed after it. The
 * place is seed · n / 2³² (the LCG's high bits, its good ones), not seed % n: a division per
 * point was a seventh of a level order's time.
 */
static u32 shuffle_range(u32 *slot, u32 from, u32 to, u32 seed) {
	if (to <= from + 1) return seed;
	for (u32 j = to - 1; j > from; j--) {
		seed = seed * 1664525u + 1013904223u;
		u32 r = from + (u32)(((u64)seed * (j - from + 1)) >> 32);
		u32 t = slot[j];
		slot[j] = slot[r];
		slot[r] = t;
	}
	return seed;
}

/**
 * Level order of a node's m points, in Morton order (`keys`: `levels` bits per axis over the
 * node's box; `ranks`: theirs): sub-level k keeps one point in each occupied cell of a grid of
 * 2^(k+1) cells per axis (assign_levels), for k = 0 … levels − 1; points left after the last
 * sub-level (closer together than its cells) join the last, and sub-levels after the last that
 * holds a point are left out. Within a sub-level a fixed shuffle: a prefix that ends inside it is
 * spread over the whole node (in Morton order it would be one corner of it).
 *
 * target[j] receives point j's place: a writer then reads the points in Morton order (memory in
 * order) and writes each to its place in the node's file. levelCounts receives the cumulative
 * count of each sub-level that holds points; returns how many do.
 */
static u32 level_order(const u64 *keys, const u32 *ranks, u32 m, u32 levels, u8 *level, u32 *slot,
					   u32 *target, u32 *levelCounts) {
	for (u32 j = 0; j < m; j++) level[j] = 255;
	assign_levels(keys, ranks, levels, level, m);
	u32 counts[KEY_BITS + 1] = {0};
	u32 used = 0;
	for (u32 j = 0; j < m; j++) {
		if (level[j] == 255) level[j] = (u8)(levels - 1);
		counts[level[j]]++;
		if (level[j] + 1u > used) used = level[j] + 1u;
	}
	u32 starts[KEY_BITS + 1];
	for (u32 k = 0, sum = 0; k < used; k++) {
		starts[k] = sum;
		sum += counts[k];
		levelCounts[k] = sum;
	}
	for (u32 j = 0; j < m; j++) slot[starts[level[j]]++] = j;
	u32 seed = 0x9e3779b9u;
	for (u32 k = 0, from = 0; k < used; from = levelCounts[k++])
		seed = shuffle_range(slot, from, levelCounts[k], seed);
	for (u32 p = 0; p < m; p++) target[slot[p]] = p;
	return used;
}

/**
 * The Morton keys of the n triples p (`bits` ≤ KEY_BITS per axis over [min, min + size)³, as
 * morton_keys), sorted, with order[j] the triple of the j-th key (a bucket's build, and
 * level_order_of). keys2 and order2 hold n each.
 */
EXPORT(morton_order)
void morton_order(const double *p, u32 n, double x0, double y0, double z0, double size, u32 bits,
				  u64 *keys, u64 *keys2, u32 *order, u32 *order2) {
	morton_keys(p, n, x0, y0, z0, size, bits, keys);
	for (u32 i = 0; i < n; i++) order[i] = i;
	radix_sort(keys, order, keys2, order2, n, 3 * bits);
}

/**
 * The level order of n points in any order (the single layout, and the ancestors of the
 * buckets): keys of `levels` bits over the box, sorted with the points (order: the points in
 * Morton order), then level_order. order2 holds n and becomes the slots.
 */
EXPORT(level_order_of)
u32 level_order_of(const double *p, u32 n, double x0, double y0, double z0, double size, u32 levels,
				   u64 *keys, u64 *keys2, u32 *order, u32 *order2, u32 *ranks, u8 *level, u32 *target,
				   u32 *levelCounts) {
	morton_order(p, n, x0, y0, z0, size, levels, keys, keys2, order, order2);
	for (u32 j = 0; j < n; j++) ranks[j] = point_rank(p + 3 * (u64)order[j]);
	return level_order(keys, ranks, n, levels, level, order2, target, levelCounts);
}

/**
 * What the sampling hands to JavaScript, once per node and depth:
 * the points out[from…to) (indices into the bucket, in Morton order); for a node of the bucket's
 * subtree (depth ≥ the bucket's) also its place (prefix: the node's Morton digits under the
 * bucket) and its level order (target[from…to), levelCounts[0…used)).
 */
__attribute__((import_module("env"), import_name("emit"))) void emit(u32 depth, double prefix,
																		u32 from, u32 to, u32 used);

/**
 * Samples the n points of one bucket (the subtree of a node of depth `bucketDepth`), in Morton
 * order over the bucket's box (keys sorted, KEY_BITS per axis), into the nodes of every depth:
 * emit is called once per node and depth with its points; for depths above the bucket, they are
 * this bucket's share of its ancestor there. A node whose box holds at most `leafPoints` points
 * left (or at maxDepth, or where the keys run out of bits) takes all of them and is a leaf. An
 * inner node samples each of its octants, but keeps all of an octant's points where its child
 * would hold fewer than `minChildPoints` (a node of a few hundred points costs a loader a request,
 * and the packer three files, for almost nothing). Each node of the bucket's subtree gets its
 * level order: GRID_BITS sub-levels for an inner node that keeps no octant whole (its children
 * hold the finer points); a leaf's, and a node's that keeps an octant, go on as far as the keys
 * resolve.
 *
 * A bucket deeper than GRID_BITS lies inside one cell of the ancestors above depth
 * bucketDepth − GRID_BITS: their points were taken out when the bucket was split off (worker.js,
 * split).
 */
EXPORT(sample_bucket)
void sample_bucket(u64 *keys, const u32 *ranks, u32 n, u32 bucketDepth, u32 maxDepth, u32 leafPoints,
				   u32 minChildPoints, u32 *alive, u32 *selected, u8 *taken, u32 *out, u32 *target,
				   u64 *nodeKeys, u32 *nodeRanks, u8 *level, u32 *slot, u32 *levelCounts) {
	const u32 P = bucketDepth;
	for (u32 i = 0; i < n; i++) {
		alive[i] = i;
		taken[i] = 0;
	}
	u32 written = 0;
	// The ancestors' shares, depth by depth over the whole bucket: a few points each, marked taken
	// and removed once, after the last ancestor.
	u32 remaining = n; // alive and not taken
	for (u32 d = P > GRID_BITS ? P - GRID_BITS : 0; d < P && remaining > 0; d++) {
		u32 shift = 3 * (u32)(KEY_BITS - (GRID_BITS + d - P));
		u32 m = sample_cells(alive, keys, ranks, taken, selected, shift, 0, n, 0);
		for (u32 j = 0; j < m; j++) {
			out[written + j] = alive[selected[j]];
			taken[selected[j]] = 1;
		}
		emit(d, 0, written, written + m, 0);
		written += m;
		remaining -= m;
	}
	if (remaining == 0) return;
	if (remaining < n) n = remove_selected(alive, keys, 0, n, selected, 0, taken);
	// The bucket's own nodes, depth first: a node's points are one run of the alive points (its
	// Morton range), which its sampling shortens, then its children's runs; a subtree's arrays are
	// then in cache while it is sampled (depth by depth, every depth streamed the whole bucket).
	u32 stack[3 * 8 * (KEY_BITS + 2)];
	u32 top = 0;
	stack[top++] = P;
	stack[top++] = 0;
	stack[top++] = n;
	while (top > 0) {
		const u32 end = stack[--top];
		const u32 start = stack[--top];
		const u32 d = stack[--top];
		const i32 bits = (i32)(GRID_BITS + d) - (i32)P; // per axis, of this depth's cells in the bucket
		const int last = d >= maxDepth || bits >= KEY_BITS;
		const u32 shift = 3 * (u32)(KEY_BITS - bits);
		const u32 nodeShift = 3 * (KEY_BITS - (d - P));
		const u32 below = KEY_BITS - (d - P);
		const int leaf = last || end - start <= leafPoints;
		const u32 childShift = nodeShift - 3;
		u32 m = 0;
		int whole = leaf; // the node keeps points finer than its grid: their sub-levels go on
		if (leaf)
			for (u32 j = start; j < end; j++) selected[m++] = j;
		else
			for (u32 from = start; from < end;) {
				const u32 to = range_end(keys, childShift, from, end);
				const u32 before = m;
				m = sample_cells(alive, keys, ranks, 0, selected, shift, from, to, m);
				const u32 rest = to - from - (m - before);
				if (rest > 0 && rest < minChildPoints) {
					// The octant's sample is dropped: all its points stay here, in order.
					m = before;
					for (u32 j = from; j < to; j++) selected[m++] = j;
					whole = 1;
				}
				from = to;
			}
		const u32 levels = whole ? below : GRID_BITS;
		const u32 drop = 3 * (below - levels);
		const u64 mask = ((u64)1 << (3 * levels)) - 1;
		u32 *indices = out + written;
		for (u32 j = 0; j < m; j++) {
			u32 s = selected[j];
			indices[j] = alive[s];
			nodeKeys[j] = (keys[s] >> drop) & mask;
			nodeRanks[j] = ranks[alive[s]];
		}
		u32 used = level_order(nodeKeys, nodeRanks, m, levels, level, slot, target + written, levelCounts);
		emit(d, (double)(keys[start] >> nodeShift), written, written + m, used);
		written += m;
		if (leaf) continue;
		// The node's points out of its run, then its children's runs (in any order: what a node
		// holds does not depend on when it is sampled).
		const u32 kept = remove_selected(alive, keys, start, end, selected, m, taken);
		for (u32 from = start; from < kept;) {
			u32 to = range_end(keys, childShift, from, kept);
			stack[top++] = d + 1;
			stack[top++] = from;
			stack[top++] = to;
			from = to;
		}
	}
}

/**
 * Sends the n rows (`words` 32-bit words each, x y z at p) to the buckets of a partition, `bits`
 * levels below the box [x0, x0 + size)³ (0: one bucket), but row `exclude` (when ≥ 0; row n − 1
 * takes its place): sorted[] receives the rows bucket by bucket, in their order within each
 * (a stable sort by the bucket's Morton key), and runs[] a pair per bucket, its key and where its
 * rows end. Returns the number of buckets. keys, keys2, order and order2 hold n each.
 */
EXPORT(bucket_rows)
u32 bucket_rows(const double *p, u32 n, double x0, double y0, double z0, double size, u32 bits,
				i32 exclude, const u32 *rows, u32 words, u64 *keys, u64 *keys2, u32 *order, u32 *order2,
				u32 *sorted, u32 *runs) {
	for (u32 i = 0; i < n; i++) order[i] = i;
	u32 kept = n;
	if (exclude >= 0) {
		order[exclude] = n - 1;
		order[n - 1] = (u32)exclude;
		kept = n - 1;
	}
	if (kept == 0) return 0;
	if (bits > 0) {
		// A key per place of the sequence: morton_keys' cells, their bits (≤ 7) spread in 32 bits.
		const double cells = (double)(1 << bits);
		const double f = cells / size;
		const double top = cells - 1;
		for (u32 j = 0; j < kept; j++) {
			const double *q = p + 3 * (u64)order[j];
			keys[j] = spread7((u32)cell(q[0], x0, f, top)) << 2 | spread7((u32)cell(q[1], y0, f, top)) << 1 |
					  spread7((u32)cell(q[2], z0, f, top));
		}
		radix_sort(keys, order, keys2, order2, kept, 3 * bits); // ≤ 21 bits: one or two passes
	}
	gather(rows, sorted, order, kept, words);
	u32 m = 0;
	for (u32 start = 0; start < kept;) {
		u32 end = start + 1;
		if (bits > 0)
			while (end < kept && keys[end] == keys[start]) end++;
		else
			end = kept;
		runs[2 * m] = bits > 0 ? (u32)keys[start] : 0;
		runs[2 * m + 1] = end;
		m++;
		start = end;
	}
	return m;
}

/**
 * A node's rows in its own order: to's row target[j] = from's row source[j] (rows of `words`
 * 32-bit words). The node's columns are then made from its rows in order, in cache.
 */
EXPORT(scatter)
void scatter(const u32 *from, u32 *to, const u32 *source, const u32 *target, u32 n, u32 words) {
	for (u32 j = 0; j < n; j++) {
		const u32 *row = from + (u64)source[j] * words;
		u32 *place = to + (u64)target[j] * words;
		for (u32 k = 0; k < words; k++) place[k] = row[k];
	}
}

/**
 * x y z of n rows (`stride` bytes apart) into p, their box into box (least x y z, greatest
 * x y z), in one pass: for LAS records (`las`: sx sy sz ox oy oz; X Y Z the rows' first three
 * Int32s) X · scale + offset, as JavaScript computes it (src/rows.js); else (las 0) the rows'
 * first three Float64s. Returns the index in p of the first value that is not a finite number,
 * or −1 (the box is only meaningful then). With colorAt ≥ 0 (the byte of the rows' Uint16 r g b),
 * color receives their largest value and the OR of their low bytes.
 */
EXPORT(positions_of)
i32 positions_of(const u8 *rows, u32 stride, u32 n, const double *las, double *p, double *box,
				 i32 colorAt, u32 *color) {
	if (colorAt >= 0) {
		// The colours' largest value and the bits of their low bytes (node-files.js, colorRuleOf).
		u32 largest = 0, low = 0;
		const u8 *c = rows + colorAt;
		for (u32 i = 0; i < n; i++, c += stride) {
			u16 r, g, b;
			__builtin_memcpy(&r, c, 2);
			__builtin_memcpy(&g, c + 2, 2);
			__builtin_memcpy(&b, c + 4, 2);
			const u32 m = r > g ? (r > b ? r : b) : (g > b ? g : b);
			largest = m > largest ? m : largest;
			low |= (u32)(r | g | b);
		}
		color[0] = largest;
		color[1] = low & 255;
	}
	double x0 = __builtin_inf(), y0 = x0, z0 = x0, x1 = -x0, y1 = x1, z1 = x1;
	int finite = 1;
	// One pass: each triple made, stored, checked and bounded.
#define BOUND(x, y, z)                                                                             \
	/* x − x is 0 for a finite x, NaN for an infinite or NaN one. */                               \
	finite &= (x - x == 0) & (y - y == 0) & (z - z == 0);                                          \
	x0 = x < x0 ? x : x0;                                                                          \
	x1 = x > x1 ? x : x1;                                                                          \
	y0 = y < y0 ? y : y0;                                                                          \
	y1 = y > y1 ? y : y1;                                                                          \
	z0 = z < z0 ? z : z0;                                                                          \
	z1 = z > z1 ? z : z1;
	if (las) {
		const double sx = las[0], sy = las[1], sz = las[2];
		const double ox = las[3], oy = las[4], oz = las[5];
		for (u32 i = 0; i < n; i++, rows += stride) {
			const i32 *xyz = (const i32 *)rows;
			const double x = (double)xyz[0] * sx + ox, y = (double)xyz[1] * sy + oy,
						 z = (double)xyz[2] * sz + oz;
			p[3 * i] = x;
			p[3 * i + 1] = y;
			p[3 * i + 2] = z;
			BOUND(x, y, z)
		}
	} else
		for (u32 i = 0; i < n; i++, rows += stride) {
			double x, y, z;
			__builtin_memcpy(&x, rows, 8);
			__builtin_memcpy(&y, rows + 8, 8);
			__builtin_memcpy(&z, rows + 16, 8);
			p[3 * i] = x;
			p[3 * i + 1] = y;
			p[3 * i + 2] = z;
			BOUND(x, y, z)
		}
#undef BOUND
	box[0] = x0;
	box[1] = y0;
	box[2] = z0;
	box[3] = x1;
	box[4] = y1;
	box[5] = z1;
	if (finite) return -1;
	for (u32 i = 0; i < 3 * n; i++)
		if (!__builtin_isfinite(p[i])) return (i32)i;
	return -1;
}

/**
 * One column of n rows (`stride` bytes apart): the `size` bytes at byte `at` of each row, in
 * order; a one-byte field is (byte >> shift) & mask (a LAS bit field; 0, 255: the byte).
 */
EXPORT(extract)
void extract(const u8 *rows, u32 stride, u32 n, u32 at, u32 size, u32 mask, u32 shift, u8 *out) {
	rows += at;
	if (size == 1)
		for (u32 i = 0; i < n; i++, rows += stride) out[i] = (u8)((rows[0] >> shift) & mask);
	else if (size == 2)
		for (u32 i = 0; i < n; i++, rows += stride, out += 2) __builtin_memcpy(out, rows, 2);
	else if (size == 6)
		for (u32 i = 0; i < n; i++, rows += stride, out += 6) __builtin_memcpy(out, rows, 6);
	else if (size == 8)
		for (u32 i = 0; i < n; i++, rows += stride, out += 8) __builtin_memcpy(out, rows, 8);
	else
		for (u32 i = 0; i < n; i++, rows += stride, out += size)
			for (u32 k = 0; k < size; k++) out[k] = rows[k];
}

/** The colour rule's sRGB byte of every 16-bit value (src/node-files.js), set once per run. */
static u8 color_rule[65536];

EXPORT(color_table) u8 *color_table(void) { return color_rule; }

/** sRGB bytes of n 16-bit colour values, by the colour rule. */
EXPORT(map_colors) void map_colors(const uint16_t *color, u32 n, u8 *rgb) {
	for (u32 i = 0; i < n; i++) rgb[i] = color_rule[color[i]];
}

/**
 * JavaScript's Math.round (halves up, as V8 computes it: the ceiling, less 1 when that is more
 * than a half above), for the same coordinates. The 1 is the sign bit of v − (r − ½), which is
 * negative exactly when r − ½ > v: a comparison would be compiled to a select of doubles, which
 * V8 makes a branch, and these fractions mispredict half the time (the quantisation took four
 * times as long).
 */
static inline double round_half_up(double v) {
	double r = __builtin_ceil(v);
	double d = v - (r - 0.5);
	u64 bits;
	__builtin_memcpy(&bits, &d, 8);
	return r - (double)(u32)(bits >> 63);
}

/**
 * A node's positions as BinaryGeometry's Int16 (docs/point-octree.md): axis k of the triples at
 * p, less origin[k], quantised over [center[k] − size[k]/2, center[k] + size[k]/2] (an axis of
 * size 0 is all zeros); `frame` holds origin, center and size. Returns the largest error.
 */
EXPORT(quantize) double quantize(const double *p, u32 n, const double *frame, int16_t *coords) {
	// An axis of size 0 gets factors 0: every value is then 0 and its error |x − center|.
	const double ox = frame[0], oy = frame[1], oz = frame[2];
	const double cx = frame[3], cy = frame[4], cz = frame[5];
	const double fx = frame[6] > 0 ? 32767 / frame[6] : 0, gx = frame[6] > 0 ? frame[6] / 32767 : 0;
	const double fy = frame[7] > 0 ? 32767 / frame[7] : 0, gy = frame[7] > 0 ? frame[7] / 32767 : 0;
	const double fz = frame[8] > 0 ? 32767 / frame[8] : 0, gz = frame[8] > 0 ? frame[8] / 32767 : 0;
	double ex = 0, ey = 0, ez = 0;
	for (u32 i = 0; i < n; i++, p += 3, coords += 3) {
		const double x = p[0] - ox, y = p[1] - oy, z = p[2] - oz;
		const double u = round_half_up((x - cx) * fx);
		const double v = round_half_up((y - cy) * fy);
		const double w = round_half_up((z - cz) * fz);
		coords[0] = (int16_t)(i32)u;
		coords[1] = (int16_t)(i32)v;
		coords[2] = (int16_t)(i32)w;
		const double a = __builtin_fabs(cx + u * gx - x);
		const double b = __builtin_fabs(cy + v * gy - y);
		const double c = __builtin_fabs(cz + w * gz - z);
		ex = a > ex ? a : ex;
		ey = b > ey ? b : ey;
		ez = c > ez ? c : ez;
	}
	return ex > ey ? (ex > ez ? ex : ez) : (ey > ez ? ey : ez);
}
