// A worker thread of x3d-pack: decodes chunks into spill buckets, splits
// buckets, builds the subtrees of buckets and finishes nodes. Every task's
// state is in its message and in files; see pack.js for the passes.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parentPort, workerData } from 'node:worker_threads';
import { columnSpecs } from './columns.js';
import { decodeChunk, decodeRecords } from './inputs/decode.js';
import { digits, nodeBox, GRID_BITS } from './octree.js';
import { forEachBlock, readSpill, SpillWriter } from './spill.js';
import { colorTable, writeNode } from './node-files.js';
import { bucketRows, buildBucket, levelOrderOf, pointRanks, setColorTable } from './kernels.js';
import { rowCodec, rowWords } from './rows.js';
import { lap, stageTimes, startTask, timeStages } from './stages.js';
import { assembleTree } from './tree.js';
import { chunkFiles } from './x3d.js';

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
		// A chunk's runs are large: each written as it comes, from the module's memory (budget 0).
		decodeWriter = new SpillWriter(job.spillDir, `w${index}`, job.codec.stride, 0);
		return {};
	},

	async decode({ chunk, partition }) {
		const { codec, source } = job;
		let rows;
		let count = chunk.count;
		if (source.kind === 'las') {
			// The records are the rows: no columns are made before a node is written.
			rows = await decodeRecords(source, chunk);
		} else {
			const columns = await decodeChunk(source, chunk, job.specs);
			rows = codec.fromColumns(columns);
			count = columns.count; // a text chunk's count is known once it is read
		}
		lap('decode');
		const cells = cellsOf(partition);
		const sent = bucketRows(rows, count, codec, cells, -1);
		if (sent.nonFinite >= 0) {
			const error = new Error(
				`x3d-pack: ${source.file}: point ${chunk.first + sent.nonFinite} has a non-finite coordinate (${sent.value})`,
			);
			error.name = 'InputError';
			throw error;
		}
		const stats = { min: sent.min, max: sent.max, color: sent.color };
		if (source.compressed && source.bounds) checkLazBounds(stats, source, chunk);
		lap('decode: positions and checks');
		appendRuns(sent, partition, cells, decodeWriter);
		lap('decode: bucketing and spill');
		return { count, ...stats, buckets: decodeWriter.take() };
	},

	/** The bench's floor (bench/bench.js): a chunk decoded and dropped, and the seconds it took. */
	async decodeOnly({ chunk }) {
		const started = performance.now();
		if (job.source.kind === 'las') await decodeRecords(job.source, chunk);
		else await decodeChunk(job.source, chunk, job.specs);
		return { count: chunk.count, seconds: (performance.now() - started) / 1000 };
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
				const exclude = cut?.block === block ? cut.index : -1;
				if (exclude >= 0) ancestorWriter.append(ancestor, rowWords(rows), Uint32Array.of(exclude));
				const partition = { cube, depth: depth + levels, within: bucket };
				const cells = cellsOf(partition);
				appendRuns(bucketRows(rows, count, job.codec, cells, exclude), partition, cells, writer);
			});
		} finally {
			writer.end();
			ancestorWriter.end();
		}
		lap('split');
		return { buckets: writer.take(), ancestors: ancestorWriter.take() };
	},

	build({ bucket, files, count, cube, maxDepth, leafPoints, minChildPoints, tag }) {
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
				minChildPoints,
			},
			(rows) => readSpill(files, codec.stride, count, rows),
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
		const chunks = nodes.length && job.scene ? bucketChunks(bucket, nodes, cube) : [];
		lap('build: hierarchy chunks');
		return { nodes, ancestors, chunks };
	},

	finish({ name, files, count, cube, levels }) {
		const { codec } = job;
		const order = levelOrderOf(
			count,
			codec,
			(rows) => readSpill(files, codec.stride, count, rows),
			nodeBox(cube, name),
			levels,
		);
		lap('finish: level order');
		return { nodes: [writeNode(job, name, order)] };
	},
};

/**
 * The hierarchy chunks below a bucket's node (x3d.js, chunkFiles), written here as soon as the
 * bucket is built: its subtree is final, and the main thread then writes only those above the
 * buckets (pack.js). The chunk roots are every `step` levels from the root, so the first below the
 * bucket is at the next multiple of `step`. Returns their names (pack.js skips them).
 */
function bucketChunks(bucket, nodes, cube) {
	const { step, spacing } = job.scene;
	const depth = bucket.length - 1;
	const first = Math.max(step, Math.ceil(depth / step) * step);
	let roots = [assembleTree(nodes, bucket).root];
	for (let d = depth; d < first; d++) roots = roots.flatMap((node) => node.children);
	const tree = { cube, spacing, layout: 'octree', attributes: job.schema.attributes };
	return chunkFiles(tree, step, roots, (name, text) =>
		writeFileSync(join(job.outDir, 'h', `${name}.x3d`), text),
	);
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
		const ranks = pointRanks(count, job.codec, (into) => into.set(rows));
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
 * The cells that send points to buckets (kernels.js, bucketRows): the nodes of depth
 * `partition.depth` within node `partition.within` ('r' when not given); none without a
 * partition (the root cube not known yet: everything goes to one bucket).
 */
function cellsOf(partition) {
	if (!partition || partition.depth === 0) return null;
	const within = partition.within ?? 'r';
	const { min, size } = nodeBox(partition.cube, within);
	return { min, size, bits: partition.depth - (within.length - 1) };
}

/** Appends the buckets' rows that bucketRows sorted (`sent`, by `cells`) to their spill files. */
function appendRuns({ sorted, runs }, partition, cells, writer) {
	const { stride } = job.codec;
	const within = partition?.within ?? 'r';
	const levels = cells?.bits ?? 0;
	let start = 0;
	for (const { key, end } of runs) {
		let name = within;
		for (let i = levels - 1; i >= 0; i--) name += (key >>> (3 * i)) & 7;
		writer.appendRows(name, sorted.subarray(start * stride, end * stride), end - start);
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
