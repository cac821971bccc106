// x3d-pack's WebAssembly kernels (wasm/kernels.c, through src/kernels.js) against the
// JavaScript implementation they replaced (test/support/octree-reference.js): for the same
// points, the same nodes at every depth, the same points in each (in the same order), the
// same level orders and ranks. Buckets of every kind: the root, deep buckets (past depth 7,
// where the ancestors above depth − 7 are out), clusters, coincident points, points on the
// box's faces, leaves that run out of key bits.
import { describe, expect, it } from 'vitest';
import {
	buildBucket,
	levelOrderOf,
	pointRanks as kernelRanks,
} from '../../packages/x3d-pack/src/kernels.js';
import {
	GRID_BITS,
	KEY_BITS,
	bucketKeys,
	levelOrder,
	nodeBox,
	pointRanks,
	radixSort,
	sampleBucket,
} from '../support/octree-reference.js';

/** A seeded generator, so that failures repeat. */
function random(seed) {
	let s = seed >>> 0;
	return () => {
		s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
		return s / 2 ** 32;
	};
}

/**
 * Points in the box of `bucket` (of the unit-free cube below): a surface, a tight cluster,
 * coincident points and points on the box's faces, in a random order.
 */
function pointsIn(box, n, seed) {
	const rand = random(seed);
	const p = new Float64Array(n * 3);
	for (let i = 0; i < n; i++) {
		const kind = rand();
		const u = rand();
		const v = rand();
		let xyz;
		if (kind < 0.6) xyz = [u, v, 0.4 + 0.1 * Math.sin(u * 9) * Math.cos(v * 7) + rand() * 0.01];
		else if (kind < 0.8) xyz = [0.3 + u * 1e-4, 0.6 + v * 1e-4, 0.2 + rand() * 1e-4];
		else if (kind < 0.9) xyz = [0.75, 0.25, 0.5];
		else xyz = [u < 0.5 ? 0 : 1 - 2 ** -53, v, rand() < 0.5 ? 0 : rand()];
		for (let k = 0; k < 3; k++) p[i * 3 + k] = box.min[k] + xyz[k] * box.size;
	}
	return p;
}

const cube = { min: [1000.5, -2000.25, 30], size: 512 };

/** The reference's build of one bucket (x3d-pack's worker.js, build, at 243bf56). */
function referenceBuild(positions, bucket, limits) {
	const n = positions.length / 3;
	const keys = bucketKeys(positions, n, cube, bucket).slice();
	const order = Uint32Array.from({ length: n }, (_, i) => i);
	radixSort(keys, order);
	const position = new Float64Array(n * 3);
	order.forEach((i, j) => position.set(positions.subarray(i * 3, i * 3 + 3), j * 3));
	const ranks = pointRanks(position, n);
	const emits = [];
	sampleBucket(
		position,
		n,
		cube,
		bucket,
		limits,
		(depth, name, indices, whole, nodeKeys) => {
			if (depth < bucket.length - 1) {
				emits.push({ depth, name, indices: Array.from(indices) });
				return;
			}
			const below = KEY_BITS - (depth - (bucket.length - 1));
			const levels = whole ? below : GRID_BITS;
			const drop = 2 ** -(3 * (below - levels));
			const wrap = 8 ** levels;
			for (let i = 0; i < nodeKeys.length; i++) {
				const k = Math.floor(nodeKeys[i] * drop);
				nodeKeys[i] = k - Math.floor(k / wrap) * wrap;
			}
			const { source, target, levelCounts } = levelOrder(
				position,
				indices,
				nodeBox(cube, name),
				levels,
				nodeKeys,
				ranks,
			);
			emits.push({
				depth,
				name,
				indices: Array.from(source),
				target: Array.from(target),
				levelCounts,
			});
		},
		keys,
		ranks,
	);
	return { emits, order: Array.from(order) };
}

/** Emits in one order: by depth, then name (one emit a node and depth). */
const byDepthAndName = (emits) =>
	[...emits].sort((a, b) => a.depth - b.depth || (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));

/**
 * Rows of a point's x y z (three Float64s, as rows.js lays out columns) and its index (a Uint32
 * after them, to see the order the kernels sort the rows into), no value columns.
 */
const rowsOnly = { stride: 32, fields: [], rowPositions: {} };

/** `positions` into rows of rowsOnly, each with its point's index. */
function writeRows(rows, positions) {
	const xyz = new Float64Array(rows.buffer, rows.byteOffset, rows.byteLength / 8);
	const words = new Uint32Array(rows.buffer, rows.byteOffset, rows.byteLength / 4);
	for (let i = 0; i < positions.length / 3; i++) {
		xyz.set(positions.subarray(i * 3, i * 3 + 3), i * 4);
		words[i * 8 + 6] = i;
	}
}

/** The kernels' build of the same bucket (src/kernels.js, buildBucket). */
function kernelBuild(positions, bucket, limits) {
	const n = positions.length / 3;
	const emits = [];
	let rowOrder;
	buildBucket(
		{ count: n, codec: rowsOnly, box: nodeBox(cube, bucket), depth: bucket.length - 1, ...limits },
		(rows) => writeRows(rows, positions),
		({ depth, prefix, indices, rows, node }) => {
			const words = new Uint32Array(rows.buffer, rows.byteOffset, n * 8);
			rowOrder ??= Array.from({ length: n }, (_, j) => words[j * 8 + 6]);
			let digits = '';
			for (let i = depth - bucket.length; i >= 0; i--) digits += Math.floor(prefix / 8 ** i) % 8;
			const name = node ? bucket + digits : bucket.slice(0, depth + 1);
			const emit = { depth, name, indices: Array.from(indices) };
			if (node)
				Object.assign(emit, { target: Array.from(node.target), levelCounts: node.levelCounts });
			emits.push(emit);
		},
	);
	return { emits, order: rowOrder };
}

describe('x3d-pack kernels against the JavaScript implementation', () => {
	const cases = [
		['the root bucket', 'r', 20_000, 1],
		['a bucket of depth 3 (its share of 3 ancestors)', 'r415', 12_000, 2],
		['a deep bucket (depth 9: the ancestors above depth 2 are out)', 'r4150263', 8_000, 3],
		['small leaves, every depth', 'r2', 6_000, 4],
	];
	/** Points per node and subtree, by name, of a build's emits (the bucket's own nodes). */
	const subtrees = (emits, bucket) => {
		const own = emits.filter((e) => e.depth >= bucket.length - 1);
		return own.map((e) => ({
			...e,
			subtree: own
				.filter((d) => d.name.startsWith(e.name))
				.reduce((sum, d) => sum + d.indices.length, 0),
		}));
	};
	for (const [what, bucket, n, seed] of cases)
		for (const keep of [true, false])
			it(`${what}${keep ? '' : ', every child kept however small'}: the same nodes, points, orders and level counts`, () => {
				const positions = pointsIn(nodeBox(cube, bucket), n, seed);
				const leafPoints = seed === 4 ? 64 : 1024;
				const limits = { maxDepth: 30, leafPoints, minChildPoints: keep ? leafPoints / 8 : 0 };
				const reference = referenceBuild(positions, bucket, limits);
				const kernels = kernelBuild(positions, bucket, limits);
				expect(reference.emits.length).toBeGreaterThan(3);
				expect(kernels.order).toEqual(reference.order);
				expect(kernels.emits.length).toBe(reference.emits.length);
				// The kernels visit the bucket's nodes depth first, the reference depth by depth.
				const emits = byDepthAndName(kernels.emits);
				byDepthAndName(reference.emits).forEach((emit, i) =>
					expect(emits[i], `${emit.depth} ${emit.name}`).toEqual(emit),
				);
				// Below the bucket's node, no subtree is smaller than minChildPoints; with it, some node
				// kept an octant (its sub-levels go on past GRID_BITS though it has children).
				const nodes = subtrees(reference.emits, bucket);
				const children = nodes.filter((e) => e.name !== bucket);
				const smallest = Math.min(...children.map((e) => e.subtree));
				if (keep) expect(smallest).toBeGreaterThanOrEqual(limits.minChildPoints);
				else expect(smallest).toBeLessThan(leafPoints / 8);
				const kept = nodes.filter(
					(e) =>
						e.levelCounts.length > GRID_BITS &&
						nodes.some((c) => c.name.length === e.name.length + 1 && c.name.startsWith(e.name)),
				);
				expect(kept.length > 0).toBe(keep);
			});

	it('a maxDepth that stops the sampling: its nodes are leaves that keep every point', () => {
		const positions = pointsIn(nodeBox(cube, 'r'), 5_000, 5);
		const limits = { maxDepth: 2, leafPoints: 100, minChildPoints: 0 };
		const reference = referenceBuild(positions, 'r', limits);
		expect(byDepthAndName(kernelBuild(positions, 'r', limits).emits)).toEqual(
			byDepthAndName(reference.emits),
		);
		expect(Math.max(...reference.emits.map((e) => e.depth))).toBe(2);
	});

	it('an inner node that takes every point (each alone in its cell): no children, nothing else', () => {
		const box = nodeBox(cube, 'r');
		const rand = random(8);
		const cells = new Set();
		while (cells.size < 200) cells.add(Math.floor(rand() * 128 ** 3));
		const positions = Float64Array.from(
			[...cells].flatMap((c) => {
				const xyz = [c % 128, Math.floor(c / 128) % 128, Math.floor(c / 128 ** 2)];
				return xyz.map((v, k) => box.min[k] + ((v + 0.5) / 128) * box.size);
			}),
		);
		const limits = { maxDepth: 30, leafPoints: 50, minChildPoints: 0 };
		const reference = referenceBuild(positions, 'r', limits);
		const kernels = kernelBuild(positions, 'r', limits);
		expect(reference.emits).toHaveLength(1);
		expect(reference.emits[0].indices).toHaveLength(200);
		expect(kernels.emits).toEqual(reference.emits);
	});

	it('the level order of points in any order (single layout, ancestors) and the ranks', () => {
		const box = nodeBox(cube, 'r');
		const positions = pointsIn(box, 10_000, 6);
		const n = positions.length / 3;
		for (const levels of [1, GRID_BITS, KEY_BITS]) {
			const reference = levelOrder(
				positions,
				Uint32Array.from({ length: n }, (_, i) => i),
				box,
				levels,
			);
			const kernels = levelOrderOf(n, rowsOnly, (rows) => writeRows(rows, positions), box, levels);
			expect(Array.from(kernels.source), `levels ${levels}`).toEqual(Array.from(reference.source));
			expect(Array.from(kernels.target), `levels ${levels}`).toEqual(Array.from(reference.target));
			expect(kernels.levelCounts).toEqual(reference.levelCounts);
		}
		expect(Array.from(kernelRanks(n, rowsOnly, (rows) => writeRows(rows, positions)))).toEqual(
			Array.from(pointRanks(positions, n)),
		);
	});
});
