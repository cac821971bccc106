// x3d-pack's passes (see ../README.md, "Design"):
//  1. decode: workers decode the input's chunks and append the points to
//     spill files, one per bucket (node of the partition depth) and worker;
//  2. build: buckets too large for one worker are split into their
//     children's buckets; every other bucket is loaded by one worker, which
//     samples its subtree (writing the node files and the hierarchy chunks
//     below the bucket) and its share of its ancestors (to more spill files);
//  3. finish: the ancestors are level-ordered and written;
//  4. the root scene and the chunks above the buckets are written, and
//     everything is moved into place with the root scene last.
// Memory: a worker holds one chunk, or one bucket of at most maxBucketPoints;
// the main thread holds one summary per node, never per point.
import {
	mkdirSync,
	mkdtempSync,
	readdirSync,
	renameSync,
	rmSync,
	writeFileSync,
	existsSync,
	statSync,
} from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { basename, extname, join, resolve } from 'node:path';
import { openInput } from './inputs/open.js';
import { openMemory } from './inputs/memory.js';
import { InputError } from './inputs/errors.js';
import { WorkerPool } from './pool.js';
import { ProgressBar } from './progress.js';
import { colorRuleOf } from './node-files.js';
import { GRID, GRID_BITS, KEY_BITS } from './octree.js';
import { assembleTree } from './tree.js';
import { htmlPage, sceneFiles } from './x3d.js';

const SINGLE_LIMIT = 40_000_000;

/** The options that count something, and their least values. */
const COUNTS = [
	['workers', 1],
	['hierarchyStep', 1],
	['bucketPoints', 1],
	['maxBucketPoints', 1],
	['leafPoints', 1],
	['minChildPoints', 0],
];

/** Seconds per step, summed over the workers (stages.js: milliseconds, each worker's). */
function sumStageTimes(perWorker) {
	const sum = {};
	for (const times of perWorker)
		for (const [step, ms] of Object.entries(times)) sum[step] = (sum[step] ?? 0) + ms / 1000;
	return sum;
}

/**
 * @param {string | object} input  a file path, or points in memory (see README)
 * @param {object} options  see types/index.d.ts
 */
export async function pack(input, options = {}) {
	const started = performance.now();
	const o = {
		layout: 'octree',
		hierarchyStep: 4,
		workers: Math.max(1, availableParallelism()),
		maxBucketPoints: 500_000, // a worker needs ≈ 3 × the rows + the value columns + 87 bytes per point of its bucket (≈ 220 bytes for LAS format 3: kernels.js, buildBucket): the memory bound
		bucketPoints: 250_000,
		leafPoints: 8192,
		html: false,
		attributes: undefined,
		...Object.fromEntries(Object.entries(options).filter(([, v]) => v !== undefined)),
	};
	o.minChildPoints ??= Math.floor(o.leafPoints / 8); // no child of a few points (kernels.c, sample_bucket)
	if (!o.output) throw new TypeError('x3d-pack: options.output (a folder) is required');
	for (const [key, least] of COUNTS) {
		const value = o[key];
		if (!Number.isInteger(value) || value < least || value > 2 ** 31)
			throw new TypeError(
				`x3d-pack: options.${key} must be a whole number from ${least}, not ${value}`,
			);
	}
	if (o.layout !== 'octree' && o.layout !== 'single')
		throw new TypeError(`x3d-pack: layout '${o.layout}' is not 'octree' or 'single'`);
	const info =
		typeof input === 'string'
			? await openInput(input, o)
			: openMemory(input, { chunkPoints: o.chunkPoints });
	const name = o.name ?? (typeof input === 'string' ? basename(input, extname(input)) : 'cloud');
	if (!/^[A-Za-z0-9._-]+$/.test(name))
		throw new TypeError(`x3d-pack: name '${name}' must be letters, digits, . _ -`);
	if (o.layout === 'single' && info.pointCount > SINGLE_LIMIT)
		throw new Error(
			`x3d-pack: ${info.pointCount} points are too many for one buffer per attribute (single layout holds up to ${SINGLE_LIMIT}); use the octree layout`,
		);
	const schema = selectAttributes(info.schema, o.attributes);
	const out = resolve(o.output);
	checkOutput(out, name);
	const staging = mkdtempSync(join(out, '.x3d-pack-partial-'));
	const temp = mkdtempSync(join(o.tempDir ?? tmpdir(), 'x3d-pack-'));
	const spillDir = join(temp, 'spill');
	const ancestorDir = join(temp, 'ancestors');
	for (const dir of [join(staging, 'n'), join(staging, 'h'), spillDir, ancestorDir])
		mkdirSync(dir, { recursive: true });
	const bar = progressOf(o);
	const report = (phase, done, total) => o.onProgress?.({ phase, done, total });
	const pool = new WorkerPool(o.workers);
	let closing = null;
	const abort = () => {
		if (o.signal?.aborted)
			throw Object.assign(new Error('x3d-pack: stopped'), { name: 'AbortError' });
	};
	try {
		// The workers' job: the same for both passes but for what the decode pass cannot know yet.
		const initWorkers = (known) =>
			pool.broadcast('init', {
				source: info.source,
				schema,
				spillDir,
				ancestorDir,
				outDir: staging,
				spillBudget: o.spillBudget ?? 16 << 20,
				stageTimes: Boolean(o.stageTimes),
				...known,
			});
		await initWorkers({ origin: [0, 0, 0] });

		// 1. decode, into buckets of the header's cube when it has one.
		let total = info.pointCount;
		let cube = info.bounds ? cubeOf(info.bounds) : null;
		const depth0 = cube && o.layout === 'octree' ? partitionDepth(total, o.bucketPoints) : 0;
		const partition = cube && depth0 > 0 ? { cube, depth: depth0 } : null;
		const buckets = new Map();
		const bounds = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
		const color = { max: 0, lowBits: false };
		let decoded = 0;
		bar?.start('decode', total);
		const decodeStarted = performance.now();
		await Promise.all(
			info.chunks.map((chunk) =>
				pool.run('decode', { chunk, partition }).then((r) => {
					abort();
					decoded += r.count;
					for (let k = 0; k < 3; k++) {
						bounds.min[k] = Math.min(bounds.min[k], r.min[k]);
						bounds.max[k] = Math.max(bounds.max[k], r.max[k]);
					}
					color.max = Math.max(color.max, r.color.max);
					color.lowBits ||= r.color.lowBits;
					for (const [bucket, { count, file }] of Object.entries(r.buckets))
						addBucket(buckets, bucket, count, file);
					bar?.update(decoded);
					report('decode', decoded, total);
				}),
			),
		);
		await pool.broadcast('flush');
		bar?.end();
		const decodeSeconds = (performance.now() - decodeStarted) / 1000;
		if (info.exactCount === false) total = decoded;
		else if (decoded !== total)
			throw new Error(`x3d-pack: ${info.file}: ${decoded} points decoded, the input says ${total}`);
		if (total === 0) throw new InputError(info.file, 'no points');

		// The root cube: the header's, if every point lies in it; else the points' own (and one bucket).
		if (!cube || !inside(bounds, cube)) {
			if (cube)
				info.notes.push("points lie outside the header's bounds: the cube is made from the points");
			cube = cubeOf(bounds);
			if (buckets.size > 1 || !buckets.has('r')) {
				const files = [...buckets.values()].flatMap((b) => b.files);
				buckets.clear();
				buckets.set('r', { name: 'r', count: total, files });
			}
		}
		const origin = bounds.min.map((m, k) => Math.round((m + bounds.max[k]) / 2));
		const colorRule = colorRuleOf(color);
		const resolution = info.resolution ?? cube.size * 2 ** -40;
		const maxDepth = Math.max(0, Math.min(30, Math.ceil(Math.log2(cube.size / GRID / resolution))));
		// The workers write the hierarchy chunks below each bucket they build (worker.js, bucketChunks).
		const scene =
			o.layout === 'octree' ? { step: o.hierarchyStep, spacing: cube.size / GRID } : null;
		await initWorkers({ origin, colorRule, scene });

		// 2. build
		const nodes = [];
		const ancestors = new Map();
		const workerChunks = new Set(); // hierarchy chunks the workers wrote (worker.js, bucketChunks)
		let built = 0;
		let tag = 0;
		let largestBucket = 0; // points, of the largest bucket a worker loaded
		bar?.start('build', total);
		const buildStarted = performance.now();
		const removeFiles = (files) => files.forEach((f) => rmSync(f, { force: true }));
		if (o.layout === 'single') {
			const bucket = mergeAll(buckets, total);
			const r = await pool.run('finish', {
				name: 'r',
				files: bucket.files,
				count: total,
				cube,
				levels: KEY_BITS,
			});
			nodes.push(...r.nodes);
			removeFiles(bucket.files);
			built = total;
			largestBucket = total;
		} else {
			const handle = async (bucket) => {
				abort();
				const depth = bucket.name.length - 1;
				if (bucket.count > o.maxBucketPoints && depth < maxDepth) {
					// Down to depth GRID_BITS a bucket holds whole cells of every ancestor; a split past it
					// goes one level at a time and takes out the point of the one cell it cuts first
					// (worker.js, split), so that any density splits down to maxBucketPoints.
					const levels =
						depth >= GRID_BITS
							? 1
							: Math.min(
									GRID_BITS - depth,
									Math.max(1, Math.ceil(Math.log(bucket.count / o.bucketPoints) / Math.log(4))),
								);
					const r = await pool.run('split', {
						bucket: bucket.name,
						files: bucket.files,
						levels,
						cube,
						tag: `s${tag++}`,
					});
					removeFiles(bucket.files);
					for (const [ancestor, { count, file }] of Object.entries(r.ancestors))
						addBucket(ancestors, ancestor, count, file);
					const children = new Map();
					for (const [child, { count, file }] of Object.entries(r.buckets))
						addBucket(children, child, count, file);
					await Promise.all([...children.values()].sort((a, b) => b.count - a.count).map(handle));
					return;
				}
				largestBucket = Math.max(largestBucket, bucket.count);
				const r = await pool.run('build', {
					bucket: bucket.name,
					files: bucket.files,
					count: bucket.count,
					cube,
					maxDepth,
					leafPoints: o.leafPoints,
					minChildPoints: o.minChildPoints,
					tag: `b${tag++}`,
				});
				removeFiles(bucket.files);
				nodes.push(...r.nodes);
				for (const chunk of r.chunks) workerChunks.add(chunk);
				for (const [ancestor, { count, file }] of Object.entries(r.ancestors))
					addBucket(ancestors, ancestor, count, file);
				built += bucket.count;
				bar?.update(built);
				report('build', built, total);
			};
			await Promise.all([...buckets.values()].sort((a, b) => b.count - a.count).map(handle));
			// 3. finish the ancestors of the buckets.
			await Promise.all(
				[...ancestors.values()].map(async (a) => {
					const r = await pool.run('finish', {
						name: a.name,
						files: a.files,
						count: a.count,
						cube,
						levels: GRID_BITS,
					});
					removeFiles(a.files);
					nodes.push(...r.nodes);
				}),
			);
		}
		bar?.end();
		const buildSeconds = (performance.now() - buildStarted) / 1000;
		const stageTimes = o.stageTimes ? sumStageTimes(await pool.broadcast('stageTimes')) : undefined;
		// The workers are done: they stop on their threads while this one writes the X3D files.
		closing = pool.close();

		// 4. the X3D files, then everything into place.
		const tree = assembleTree(nodes);
		const placed = tree.root.subtreePoints;
		if (placed !== total)
			throw new Error(`x3d-pack: internal error: ${placed} of ${total} points placed`);
		const quantizationError = nodes.reduce((e, n) => Math.max(e, n.error), 0);
		const treeInfo = {
			root: tree.root,
			layout: o.layout,
			spacing:
				o.layout === 'single' ? cube.size / 2 ** tree.root.levelCounts.length : cube.size / GRID,
			depth: tree.depth,
			cube: { min: cube.min.map((m, k) => m - origin[k]), size: cube.size },
			origin,
			points: total,
			attributes: schema.attributes,
			quantizationError,
			crs: info.crs ?? {},
			source: info.file,
			title: o.title ?? name,
		};
		const { root, chunks: mainChunks } = sceneFiles(
			treeInfo,
			o.hierarchyStep,
			(chunk, text) => writeFileSync(join(staging, 'h', `${chunk}.x3d`), text),
			workerChunks,
		);
		const chunks = mainChunks + workerChunks.size;
		writeFileSync(join(staging, `${name}.x3d`), root);
		if (o.html)
			writeFileSync(join(staging, `${name}.html`), htmlPage(o.title ?? name, `${name}.x3d`));
		commit(staging, out, name, o.html);
		return {
			scene: join(out, `${name}.x3d`),
			html: o.html ? join(out, `${name}.html`) : undefined,
			points: total,
			nodes: nodes.length,
			chunks,
			depth: tree.depth,
			spacing: treeInfo.spacing,
			origin,
			cube: treeInfo.cube,
			quantizationError,
			colorRule: schema.color ? colorRule : undefined,
			attributes: treeInfo.attributes.map(({ name: n, type, components }) => ({
				name: n,
				type,
				components,
			})),
			crs: info.crs ?? {},
			notes: info.notes,
			largestBucket,
			seconds: {
				decode: decodeSeconds,
				build: buildSeconds,
				total: (performance.now() - started) / 1000,
			},
			stageTimes,
		};
	} catch (error) {
		bar?.stream.write('\n');
		rmSync(staging, { recursive: true, force: true });
		throw error;
	} finally {
		await (closing ?? pool.close());
		rmSync(temp, { recursive: true, force: true });
	}
}

function progressOf(o) {
	if (o.progress === false || o.progress === undefined) return null;
	const stream = o.progress === true ? process.stderr : o.progress;
	return new ProgressBar(stream);
}

function addBucket(map, name, count, file) {
	let b = map.get(name);
	if (!b) map.set(name, (b = { name, count: 0, files: [] }));
	b.count += count;
	if (!b.files.includes(file)) b.files.push(file);
}

function mergeAll(buckets, total) {
	return { name: 'r', count: total, files: [...buckets.values()].flatMap((b) => b.files) };
}

/** Depth of the first partition: about `bucketPoints` per bucket for a surface (4 children per level). */
function partitionDepth(count, bucketPoints) {
	return Math.max(0, Math.min(4, Math.ceil(Math.log(count / bucketPoints) / Math.log(4))));
}

function cubeOf({ min, max }) {
	const extent = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
	// A little larger than the points, so that the largest lies inside (keys are clamped anyway).
	const size = extent > 0 ? extent * (1 + 2 ** -20) : 1;
	return { min: [...min], size };
}

function inside(bounds, cube) {
	return [0, 1, 2].every(
		(k) => bounds.min[k] >= cube.min[k] && bounds.max[k] <= cube.min[k] + cube.size,
	);
}

function selectAttributes(schema, wanted) {
	if (wanted === undefined || wanted === 'all') return schema;
	const list = wanted === 'none' ? [] : wanted;
	const known = new Set(schema.attributes.map((a) => a.name));
	const missing = list.filter((n) => !known.has(n));
	if (missing.length)
		throw new TypeError(
			`x3d-pack: the input has no attribute ${missing.map((n) => `'${n}'`).join(', ')} (it has ${[...known].join(', ') || 'none'})`,
		);
	return { ...schema, attributes: schema.attributes.filter((a) => list.includes(a.name)) };
}

function checkOutput(out, name) {
	if (existsSync(out) && !statSync(out).isDirectory())
		throw new Error(`x3d-pack: the output ${out} is a file, not a folder`);
	mkdirSync(out, { recursive: true });
	const ours = new Set(['n', 'h', `${name}.x3d`, `${name}.html`]);
	const other = readdirSync(out).filter((f) => !ours.has(f) && !f.startsWith('.x3d-pack-partial-'));
	if (other.length)
		throw new Error(
			`x3d-pack: the output folder ${out} holds other files (${other.slice(0, 3).join(', ')}${other.length > 3 ? ', …' : ''}); x3d-pack writes ${name}.x3d, n/ and h/ there and replaces them: give it an empty folder`,
		);
}

/** Moves the finished output into place: the old root scene goes first, the new one comes last. */
function commit(staging, out, name, html) {
	const old = join(staging, 'old');
	mkdirSync(old);
	for (const f of [`${name}.x3d`, `${name}.html`]) rmSync(join(out, f), { force: true });
	for (const dir of ['n', 'h'])
		if (existsSync(join(out, dir))) renameSync(join(out, dir), join(old, dir));
	for (const dir of ['n', 'h']) renameSync(join(staging, dir), join(out, dir));
	if (html) renameSync(join(staging, `${name}.html`), join(out, `${name}.html`));
	renameSync(join(staging, `${name}.x3d`), join(out, `${name}.x3d`));
	rmSync(staging, { recursive: true, force: true });
	// Partial folders of runs that were killed before they could clean up.
	for (const f of readdirSync(out))
		if (f.startsWith('.x3d-pack-partial-')) rmSync(join(out, f), { recursive: true, force: true });
}
