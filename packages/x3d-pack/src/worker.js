// A worker thread of x3d-pack: decodes chunks into spill buckets, splits
// buckets, builds the subtrees of buckets and finishes nodes. Every task's
// state is in its message and in files; see pack.js for the passes.
import { parentPort, workerData } from 'node:worker_threads';
import { columnSpecs } from './columns.js';
import { decodeChunk, decodeRecords } from './inputs/decode.js';
import { cellKeys, digits, nodeBox, sortByCell, GRID_BITS } from './octree.js';
import { forEachBlock, readSpill, SpillWriter } from './spill.js';
import { colorTable, writeNode } from './node-files.js';
import { buildBucket, levelOrderOf, pointRanks, setColorTable } from './kernels.js';
import { rowCodec, rowColorStats, rowWords } from './rows.js';
import { lap, stageTimes, startTask, timeStages } from './stages.js';

const { index } = workerData;
let job = null;
let decodeWriter = null;

const handlers = {
	init(message) {
		if (message.stageTimes) timeStages();
		decodeWriter?.end();
		const specs = columnSpecs(message.schema);
		job = { ...message, specs, codec: rowCodec(message.source, specs) };
		if (job.colorRule) setColorTable(colorTable(job.colorRule));
		decodeWriter = new SpillWriter(job.spillDir, `w${index}`, job.codec.stride, job.spillBudget);
		return {};
	},

	async decode({ chunk, partition }) {
		const { codec, source } = job;
		let rows;
		let positions;
		let color;
		if (source.kind === 'las') {
			// The records are the rows: no columns are made before a node is written.
			rows = await decodeRecords(source, chunk);
			lap('decode');
			positions = codec.positions(rows, chunk.count);
			color =
				codec.colorAt === undefined
					? { max: 0, lowBits: false }
					: rowColorStats(rows, chunk.count, codec.stride, codec.colorAt);
		} else {
			const columns = await decodeChunk(source, chunk, job.specs);
			lap('decode');
			rows = codec.fromColumns(columns);
			positions = columns.arrays.position;
			color = colorStats(columns.arrays.color);
		}
		const stats = { ...positionStats(positions, source.file, chunk), color };
		if (source.compressed && source.bounds) checkLazBounds(stats, source, chunk);
		lap('decode: positions and checks');
		bucketize(positions, rowWords(rows), partition, decodeWriter);
		lap('decode: bucketing and spill');
		return { count: positions.length / 3, ...stats, buckets: decodeWriter.take() };
	},

	async decodeOnly({ chunk }) {
		if (job.source.kind === 'las') await decodeRecords(job.source, chunk);
		else await decodeChunk(job.source, chunk, job.specs);
		return { count: chunk.count };
	},

	flush() {
		decodeWriter.end();
		lap('decode: bucketing and spill');
		return {};
	},

	stageTimes,

	split({ bucket, files, levels, cube, tag }) {
		const { stride } = job.codec;
		const writer = new SpillWriter(job.spillDir, tag, stride, job.spillBudget);
		const ancestorWriter = new SpillWriter(job.ancestorDir, tag, stride, job.spillBudget);
		const depth = bucket.length - 1;
		try {
			// Past depth GRID_BITS, the bucket is one cell of its ancestor at depth − GRID_BITS (the
			// coarser ancestors' points are out already): that cell's point, the one of lowest
			// pointRank, goes to the ancestor, before the children cut the cell.
			const cut = depth >= GRID_BITS ? lowestRankOf(files) : null;
			const ancestor = bucket.slice(0, depth - GRID_BITS + 1);
			forEachBlock(files, stride, (rows, count, block) => {
				const words = rowWords(rows);
				const exclude = cut?.block === block ? cut.index : -1;
				if (exclude >= 0) ancestorWriter.append(ancestor, words, Uint32Array.of(exclude));
				const partition = { cube, depth: depth + levels, within: bucket };
				bucketize(job.codec.positions(rows, count), words, partition, writer, exclude);
			});
		} finally {
			writer.end();
			ancestorWriter.end();
		}
		lap('split');
		return { buckets: writer.take(), ancestors: ancestorWriter.take() };
	},

	build({ bucket, files, count, cube, maxDepth, leafPoints, tag }) {
		const { codec } = job;
		const nodes = [];
		const ancestors = {};
		const writer = new SpillWriter(job.ancestorDir, tag, codec.stride, job.spillBudget);
		const bucketDepth = bucket.length - 1;
		buildBucket(
			{
				count,
				codec,
				box: nodeBox(cube, bucket),
				depth: bucketDepth,
				maxDepth,
				leafPoints,
			},
			(rows, positions) => {
				readSpill(files, codec.stride, count, rows);
				codec.positions(rows, count, positions);
			},
			({ depth, prefix, indices, rows, node }) => {
				lap('build: sampling and level orders');
				if (node) nodes.push(writeNode(job, bucket + digits(prefix, depth - bucketDepth), node));
				else {
					writer.append(bucket.slice(0, depth + 1), rowWords(rows), indices);
					lap('build: ancestors spill');
				}
			},
		);
		lap('build: sampling and level orders');
		writer.end();
		lap('build: ancestors spill');
		for (const [name, { count: n, file }] of Object.entries(writer.take()))
			ancestors[name] = { count: n, file };
		return { nodes, ancestors };
	},

	finish({ name, files, count, cube, levels }) {
		const { codec } = job;
		const order = levelOrderOf(
			count,
			codec,
			(rows, positions) => {
				readSpill(files, codec.stride, count, rows);
				codec.positions(rows, count, positions);
			},
			nodeBox(cube, name),
			levels,
		);
		lap('finish: level order');
		return { nodes: [writeNode(job, name, order)] };
	},
};

/** Bounds, and a check that every position is a finite number. */
function positionStats(p, file, chunk) {
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	const count = p.length / 3;
	for (let i = 0; i < count; i++)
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
	return { min, max };
}

/** The largest colour value, and whether any low byte is set. */
function colorStats(c) {
	let max = 0;
	let lowBits = false;
	if (c)
		for (let i = 0; i < c.length; i++) {
			const v = c[i];
			if (v > max) max = v;
			if (v & 255) lowBits = true;
		}
	return { max, lowBits };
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

/** The point of the spill files of lowest pointRank (block and index in it; the first of equals). */
function lowestRankOf(files) {
	let best = null;
	let bestRank = Infinity;
	forEachBlock(files, job.codec.stride, (rows, count, block) => {
		const ranks = pointRanks(count, (positions) => job.codec.positions(rows, count, positions));
		for (let i = 0; i < count; i++) {
			const rank = ranks[i];
			if (rank < bestRank) {
				bestRank = rank;
				best = { block, index: i };
			}
		}
	});
	return best;
}

/**
 * Sends each point (but `exclude`, when ≥ 0) to the bucket (node of depth `partition.depth`)
 * it lies in; without a partition (the root cube not known yet) everything goes to 'r'.
 * @param {Float64Array} positions  of the rows
 * @param {Uint32Array} rows  rowWords of the points' rows
 */
function bucketize(positions, rows, partition, writer, exclude = -1) {
	const n = positions.length / 3;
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
		writer.append(partition?.within ?? 'r', rows, sequence);
		return;
	}
	const { cube, depth } = partition;
	const within = partition.within ?? 'r';
	const box = nodeBox(cube, within);
	const levels = depth - (within.length - 1);
	const keys = cellKeys(positions, sequence, box.min, box.size, levels);
	sortByCell(keys, sequence, 3 * levels);
	for (let start = 0; start < kept;) {
		const key = keys[start];
		let end = start + 1;
		while (end < kept && keys[end] === key) end++;
		let name = within;
		for (let i = levels - 1; i >= 0; i--) name += (key >>> (3 * i)) & 7;
		writer.append(name, rows, sequence.subarray(start, end));
		start = end;
	}
}

parentPort.on('message', async ({ id, type, args }) => {
	try {
		startTask();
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
