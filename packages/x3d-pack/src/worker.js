// A worker thread of x3d-pack: decodes chunks into spill buckets, splits
// buckets, builds the subtrees of buckets and finishes nodes. Every task's
// state is in its message and in files; see pack.js for the passes.
import { parentPort, workerData } from 'node:worker_threads';
import { columnSpecs } from './columns.js';
import { decodeChunk, decodeRecords } from './inputs/decode.js';
import {
	bucketKeys,
	cellKeys,
	levelOrder,
	nodeBox,
	radixSort,
	sampleBucket,
	sortByCell,
	GRID_BITS,
	KEY_BITS,
} from './octree.js';
import { forEachBlock, readSpill, SpillWriter } from './spill.js';
import { writeNode } from './node-files.js';
import { gather } from './gather.js';

const { index } = workerData;
let job = null;
let decodeWriter = null;

const handlers = {
	init(message) {
		decodeWriter?.end();
		job = { ...message, specs: columnSpecs(message.schema) };
		decodeWriter = new SpillWriter(job.spillDir, `w${index}`, job.specs, job.spillBudget);
		return {};
	},

	async decode({ chunk, partition }) {
		const columns = await decodeChunk(job.source, chunk, job.specs);
		const stats = columnStats(columns, job.source.file, chunk);
		if (job.source.compressed && job.source.bounds) checkLazBounds(stats, job.source, chunk);
		bucketize(columns, partition, decodeWriter);
		return { count: columns.count, ...stats, buckets: decodeWriter.take() };
	},

	async decodeOnly({ chunk }) {
		if (job.source.kind === 'las') await decodeRecords(job.source, chunk);
		else await decodeChunk(job.source, chunk, job.specs);
		return { count: chunk.count };
	},

	flush() {
		decodeWriter.end();
		return {};
	},

	split({ bucket, files, levels, cube, tag }) {
		const writer = new SpillWriter(job.spillDir, tag, job.specs, job.spillBudget);
		const ancestorWriter = new SpillWriter(job.ancestorDir, tag, job.specs, job.spillBudget);
		const depth = bucket.length - 1;
		try {
			// Past depth GRID_BITS, the bucket is one cell of its ancestor at depth − GRID_BITS (the
			// coarser ancestors' points are out already): that cell's point, the one nearest its
			// centre, goes to the ancestor, before the children cut the cell.
			const cut = depth >= GRID_BITS ? nearestToCentre(files, nodeBox(cube, bucket)) : null;
			const ancestor = bucket.slice(0, depth - GRID_BITS + 1);
			forEachBlock(files, job.specs, (columns, block) => {
				const exclude = cut?.block === block ? cut.index : -1;
				if (exclude >= 0) ancestorWriter.append(ancestor, columns, Uint32Array.of(exclude));
				const partition = { cube, depth: depth + levels, within: bucket };
				bucketize(columns, partition, writer, exclude);
			});
		} finally {
			writer.end();
			ancestorWriter.end();
		}
		return { buckets: writer.take(), ancestors: ancestorWriter.take() };
	},

	build({ bucket, files, count, cube, maxDepth, leafPoints, tag }) {
		const columns = sortedColumns(readSpill(files, job.specs, count), cube, bucket);
		const nodes = [];
		const ancestors = {};
		const writer = new SpillWriter(job.ancestorDir, tag, job.specs, job.spillBudget);
		const limits = { maxDepth, leafPoints };
		sampleBucket(
			columns.arrays.position,
			count,
			cube,
			bucket,
			limits,
			(depth, name, indices, leaf, keys) => {
				if (depth < bucket.length - 1) {
					writer.append(name, columns, indices);
					return;
				}
				// A leaf holds every point left: its sub-levels go on below the node's spacing,
				// as far as the bucket's keys resolve.
				const below = KEY_BITS - (depth - (bucket.length - 1));
				const levels = leaf ? below : GRID_BITS;
				nodeKeys(keys, below, levels);
				const box = nodeBox(cube, name);
				const order = levelOrder(columns.arrays.position, indices, box, levels, keys);
				nodes.push(writeNode(job, name, columns, order));
			},
			columns.keys,
		);
		writer.end();
		for (const [name, { count: n, file }] of Object.entries(writer.take()))
			ancestors[name] = { count: n, file };
		return { nodes, ancestors };
	},

	finish({ name, files, count, cube, levels }) {
		const columns = readSpill(files, job.specs, count);
		const all = new Uint32Array(count);
		for (let i = 0; i < count; i++) all[i] = i;
		const order = levelOrder(columns.arrays.position, all, nodeBox(cube, name), levels);
		return { nodes: [writeNode(job, name, columns, order)] };
	},
};

/**
 * The bucket's columns permuted into Morton order (one gather per column, then every pass of
 * the build reads memory in order: reading the columns in place, at random, when a node is
 * written costs more than the gather), with their sorted keys.
 */
function sortedColumns(columns, cube, bucket) {
	const keys = bucketKeys(columns.arrays.position, columns.count, cube, bucket);
	const order = new Uint32Array(columns.count);
	for (let i = 0; i < order.length; i++) order[i] = i;
	radixSort(keys, order);
	for (const s of job.specs) {
		const from = columns.arrays[s.key];
		const to = new s.ArrayType(from.length);
		gather(from, to, order, s.components);
		columns.arrays[s.key] = to;
	}
	return { ...columns, keys };
}

/** Bucket keys (`below` bits per axis left under the node) → the node's own keys of `levels` bits, in place. */
function nodeKeys(keys, below, levels) {
	const drop = 2 ** -(3 * (below - levels));
	const wrap = 8 ** levels;
	const unwrap = 1 / wrap;
	for (let i = 0; i < keys.length; i++) {
		const k = Math.floor(keys[i] * drop);
		keys[i] = k - Math.floor(k * unwrap) * wrap; // k mod 8^levels, without fmod
	}
}

/** Bounds, colour statistics, and a check that every position is a finite number. */
function columnStats(columns, file, chunk) {
	const p = columns.arrays.position;
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (let i = 0; i < columns.count; i++)
		for (let k = 0; k < 3; k++) {
			const v = p[i * 3 + k];
			if (!Number.isFinite(v)) {
				const error = new Error(
					`x3d-pack: ${file}: point ${chunk.first + i} has a non-finite coordinate (${v})`,
				);
				error.name = 'InputError';
				throw error;
			}
			if (v < min[k]) min[k] = v;
			if (v > max[k]) max[k] = v;
		}
	let colorMax = 0;
	let lowBits = false;
	const c = columns.arrays.color;
	if (c)
		for (let i = 0; i < c.length; i++) {
			const v = c[i];
			if (v > colorMax) colorMax = v;
			if (v & 255) lowBits = true;
		}
	return { min, max, color: { max: colorMax, lowBits } };
}

/**
 * Points far outside the header's bounds in a LAZ chunk: decoded past the end
 * of the data (laz-perf cannot tell), or damaged. Slightly wrong bounds pass
 * (the cube is then made from the points).
 */
function checkLazBounds(stats, source, chunk) {
	const { min, max } = source.bounds;
	for (let k = 0; k < 3; k++) {
		const margin = Math.max((max[k] - min[k]) * 0.01, source.scale[k] * 10);
		if (stats.min[k] >= min[k] - margin && stats.max[k] <= max[k] + margin) continue;
		const error = new Error(
			`x3d-pack: ${source.file} at byte ${chunk.offset}: the LAZ chunk of points ${chunk.first}–${chunk.first + chunk.count - 1} decodes to ${'xyz'[k]} = ${stats.min[k] < min[k] - margin ? stats.min[k] : stats.max[k]}, far outside the header's ${min[k]}–${max[k]}: the data is damaged, or the header's point count (${source.pointCount}) is larger than what the file holds`,
		);
		error.name = 'InputError';
		error.byte = chunk.offset;
		throw error;
	}
}

/** The point of the spill files nearest the centre of `box` (block and index in it; the first of equals). */
function nearestToCentre(files, box) {
	let best = null;
	let bestDistance = Infinity;
	forEachBlock(files, job.specs, (columns, block) => {
		const p = columns.arrays.position;
		const f = 1 / box.size; // a grid of one cell: the formula of sampleBucket's cells
		for (let i = 0; i < columns.count; i++) {
			let distance = 0;
			for (let k = 0; k < 3; k++) {
				const u = (p[i * 3 + k] - box.min[k]) * f;
				const a = u - Math.floor(u) - 0.5;
				distance += a * a;
			}
			if (distance < bestDistance) {
				bestDistance = distance;
				best = { block, index: i };
			}
		}
	});
	return best;
}

/**
 * Sends each point (but `exclude`, when ≥ 0) to the bucket (node of depth `partition.depth`)
 * it lies in; without a partition (the root cube not known yet) everything goes to 'r'.
 */
function bucketize(columns, partition, writer, exclude = -1) {
	const n = columns.count;
	const order = new Uint32Array(n);
	for (let i = 0; i < n; i++) order[i] = i;
	// The excluded point swapped to the end, and left out.
	const kept = exclude >= 0 ? n - 1 : n;
	if (exclude >= 0) {
		order[exclude] = n - 1;
		order[n - 1] = exclude;
	}
	const sequence = order.subarray(0, kept);
	if (!partition || partition.depth === 0) {
		writer.append(partition?.within ?? 'r', columns, sequence);
		return;
	}
	const { cube, depth } = partition;
	const within = partition.within ?? 'r';
	const box = nodeBox(cube, within);
	const levels = depth - (within.length - 1);
	const keys = cellKeys(columns.arrays.position, sequence, box.min, box.size, levels);
	sortByCell(keys, sequence, 3 * levels);
	for (let start = 0; start < kept;) {
		const key = keys[start];
		let end = start + 1;
		while (end < kept && keys[end] === key) end++;
		let name = within;
		for (let i = levels - 1; i >= 0; i--) name += (key >>> (3 * i)) & 7;
		writer.append(name, columns, sequence.subarray(start, end));
		start = end;
	}
}

parentPort.on('message', async ({ id, type, args }) => {
	try {
		const result = await handlers[type](args);
		parentPort.postMessage({ id, result });
	} catch (error) {
		parentPort.postMessage({
			id,
			error: {
				message: error?.message ?? String(error),
				name: error?.name,
				stack: error?.stack,
				byte: error?.byte,
				line: error?.line,
			},
		});
	}
});
