// The octree build in WebAssembly (../wasm/kernels.c: the sort, the sampling
// and the level orders, and what they mean): the tasks of worker.js call it
// through these functions. Every array of a task lies in one region of the
// module's memory, laid out before the task, so views made after the layout
// stay valid until the next task.
import { readFileSync } from 'node:fs';
import { KEY_BITS } from './octree.js';
import { lap } from './stages.js';

const wasm = new WebAssembly.Module(readFileSync(new URL('./kernels.wasm', import.meta.url)));
let onEmit = null;
const kernels = new WebAssembly.Instance(wasm, {
	env: { emit: (...args) => onEmit(...args) },
}).exports;

/**
 * One region of the module's memory for a task: `regions` are [name, bytes] in order, each
 * 8-aligned; `shared` names regions that start where another does ([name, at, offset]).
 * @param {{ what: string, advice?: string }} task  for the error when it does not fit
 */
function arena({ what, advice }, regions, shared = []) {
	const at = {};
	let bytes = 0;
	for (const [name, size] of regions) {
		at[name] = bytes;
		bytes += Math.ceil(size / 8) * 8;
	}
	for (const [name, over, offset] of shared) at[name] = at[over] + offset;
	const base = bytes < 2 ** 32 ? kernels.arena(bytes) : 0;
	if (!base)
		throw new Error(
			`x3d-pack: ${what} needs ${(bytes / 2 ** 20).toFixed(0)} MiB of build memory, more than the 4 GiB WebAssembly addresses${advice ? `: ${advice}` : ''}`,
		);
	const { buffer } = kernels.memory;
	return {
		ptr: (name) => base + at[name],
		view: (Type, name, length) => new Type(buffer, base + at[name], length),
	};
}

/**
 * A node's points and their order, for writeNode: point source[j] goes to place target[j] of its
 * level order. `columns(origin)` makes what its files hold (nodeColumns). Views valid until the
 * next task.
 * @typedef {{ source: Uint32Array, target: Uint32Array, levelCounts: number[],
 *   columns: (origin: number[]) => NodeColumns }} NodeOrder
 * @typedef {{ coords: Int16Array, min: number[], max: number[], error: number,
 *   arrays: Record<string, any>, rgb?: Uint8Array }} NodeColumns  the positions quantised to
 *   Int16 over the node's box, less origin (docs/point-octree.md), the box and the largest
 *   error; the value columns (rows.js, RowField) and the colours as sRGB bytes
 */

/** The regions of a sort and of the level orders of up to n points (both tasks have them). */
const orderRegions = (n) => [
	['keys', 8 * n],
	['keys2', 8 * n],
	['order', 4 * n],
	['order2', 4 * n],
	['ranks', 4 * n],
	['level', n],
	['levelCounts', 32 * 4],
];

/** The regions nodeColumns needs, for nodes of up to n rows of the codec (rows.js). */
const nodeRegions = (n, { stride, fields }) => [
	['nodeRows', stride * n],
	['nodePositions', 24 * n],
	['coords', 6 * n],
	['rgb', 3 * n],
	...fields.map((f) => [`value ${f.key}`, n * f.ArrayType.BYTES_PER_ELEMENT * f.components]),
	['box', 6 * 8],
	['las', 6 * 8],
	['frame', 9 * 8],
];

/**
 * x y z of the `n` rows at `rows` (of the codec) into the region `positions`, their box into
 * 'box' (kernels.c, positions_of), and with `colors` the colours' statistics into 'color': the
 * index of the first value that is not a finite number, or −1.
 */
function positionsOf({ ptr, view }, codec, rows, n, positions, colors = false) {
	const { las } = codec.rowPositions;
	if (las) view(Float64Array, 'las', 6).set(las);
	const colorAt = colors && codec.colorAt !== undefined ? codec.colorAt : -1;
	return kernels.positions_of(
		...[rows, codec.stride, n, las ? ptr('las') : 0, ptr(positions), ptr('box')],
		...[colorAt, colorAt >= 0 ? ptr('color') : 0],
	);
}

/**
 * A node's columns, all but its files in the module: its rows (from `rows`) into its own level
 * order, then from them, in order, its positions (quantised), the value columns and the colours.
 */
function nodeColumns(memory, codec, rows, source, target) {
	const { ptr, view } = memory;
	const m = source.length;
	const { stride } = codec;
	return (origin) => {
		const nodeRows = ptr('nodeRows');
		kernels.scatter(rows, nodeRows, source.byteOffset, target.byteOffset, m, stride >>> 2);
		lap('node: rows into level order');
		positionsOf(memory, codec, nodeRows, m, 'nodePositions'); // the bucket's, checked
		const box = view(Float64Array, 'box', 6);
		// p − origin rounds monotonically, so the box of the relative positions is the box less origin.
		const min = [0, 1, 2].map((k) => box[k] - origin[k]);
		const max = [0, 1, 2].map((k) => box[k + 3] - origin[k]);
		const center = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
		const size = [0, 1, 2].map((k) => max[k] - min[k]);
		view(Float64Array, 'frame', 9).set([...origin, ...center, ...size]);
		const error = kernels.quantize(ptr('nodePositions'), m, ptr('frame'), ptr('coords'));
		lap('node: positions, box, quantisation');
		const arrays = {};
		for (const f of codec.fields) {
			const out = view(f.ArrayType, `value ${f.key}`, m * f.components);
			if (f.convert) f.convert(view(Uint8Array, 'nodeRows', m * stride), m, out);
			else kernels.extract(nodeRows, stride, m, f.at, f.size, f.mask, f.shift, out.byteOffset);
			arrays[f.key] = out;
		}
		let rgb;
		if (arrays.color) {
			kernels.map_colors(arrays.color.byteOffset, 3 * m, ptr('rgb'));
			rgb = view(Uint8Array, 'rgb', 3 * m);
		}
		lap('node: value columns and colours');
		return { coords: view(Int16Array, 'coords', 3 * m), min, max, error, arrays, rgb };
	};
}

/** Sets the colour rule's table (node-files.js) that nodeColumns maps colours by. */
export function setColorTable(table) {
	new Uint8Array(kernels.memory.buffer, kernels.color_table(), 65536).set(table);
}

/**
 * The build of one bucket (worker.js, build): `fill(rows)` writes the bucket's rows (of the
 * codec, rows.js), whose x y z are then made of them (kernels.c, positions_of); then the rows are
 * sorted into Morton order over `box`, sampled into the nodes of every depth, and each node of
 * the bucket's subtree given its level order (kernels.c, sample_bucket). `emit` is called once per node and depth, with views valid until it returns.
 * @param {{ count: number, codec: import('./rows.js').RowCodec, box: { min: number[], size: number },
 *   depth: number, maxDepth: number, leafPoints: number, minChildPoints: number }} bucket
 *   depth: the bucket's; leafPoints, minChildPoints: see kernels.c, sample_bucket
 * @param {(rows: Uint8Array) => void} fill
 * @param {(e: { depth: number, prefix: number, indices: Uint32Array, rows: Uint8Array,
 *   node: NodeOrder | null }) => void} emit
 *   indices: the points (rows of `rows`, which are in Morton order); prefix: the node's Morton
 *   digits under the bucket (depth − bucket depth of them); node: its level order, for nodes at
 *   or below the bucket's depth
 */
export function buildBucket(
	{ count: n, codec, box, depth, maxDepth, leafPoints, minChildPoints },
	fill,
	emit,
) {
	const { stride } = codec;
	const rowBytes = n * stride;
	// Regions used one after the other share memory: the positions, once hashed, hold the
	// sampling's four index arrays; the sort's second buffers and the order hold a node's
	// keys, ranks and slots.
	const memory = arena(
		{
			what: `a bucket of ${n} points`,
			advice:
				"lower maxBucketPoints, or thin the points that lie closer together than the input's resolution (a bucket of them cannot be split)",
		},
		[
			['rows', rowBytes],
			['sortedRows', rowBytes],
			['positions', 24 * n],
			['taken', n],
			...orderRegions(n),
			...nodeRegions(n, codec),
		],
		[
			['alive', 'positions', 0],
			['selected', 'positions', 4 * n],
			['out', 'positions', 8 * n],
			['target', 'positions', 12 * n],
		],
	);
	const { ptr, view } = memory;
	const sortedRows = view(Uint8Array, 'sortedRows', rowBytes);
	fill(view(Uint8Array, 'rows', rowBytes));
	positionsOf(memory, codec, ptr('rows'), n, 'positions');
	lap('build: reading the spill');
	const { min, size } = box;
	kernels.morton_order(
		...[ptr('positions'), n, min[0], min[1], min[2], size, KEY_BITS],
		...['keys', 'keys2', 'order', 'order2'].map(ptr),
	);
	kernels.gather(ptr('rows'), ptr('sortedRows'), ptr('order'), n, stride >>> 2);
	// The ranks hashed in the points' order, then moved into Morton order with them.
	kernels.point_ranks(ptr('positions'), n, ptr('order2'));
	kernels.gather(ptr('order2'), ptr('ranks'), ptr('order'), n, 1);
	lap('build: keys, sort, rows into Morton order, ranks');
	const out = view(Uint32Array, 'out', n);
	const target = view(Uint32Array, 'target', n);
	const levelCounts = view(Uint32Array, 'levelCounts', 32);
	onEmit = (d, prefix, from, to, used) => {
		const indices = out.subarray(from, to);
		const node = () => {
			const targets = target.subarray(from, to);
			return {
				source: indices,
				target: targets,
				levelCounts: Array.from(levelCounts.subarray(0, used)),
				columns: nodeColumns(memory, codec, ptr('sortedRows'), indices, targets),
			};
		};
		emit({ depth: d, prefix, indices, rows: sortedRows, node: d >= depth ? node() : null });
	};
	try {
		kernels.sample_bucket(
			...[ptr('keys'), ptr('ranks'), n, depth, maxDepth, leafPoints, minChildPoints],
			...['alive', 'selected', 'taken', 'out', 'target'].map(ptr),
			...['keys2', 'order2', 'level', 'order', 'levelCounts'].map(ptr),
		);
	} finally {
		onEmit = null;
	}
}

/**
 * The level order of `count` points in any order (kernels.c, level_order_of): the single
 * layout's node, and the ancestors of the buckets. `fill(rows)` writes their rows (of the
 * codec, rows.js), as buildBucket's.
 * @param {number} count
 * @param {import('./rows.js').RowCodec} codec
 * @param {(rows: Uint8Array) => void} fill
 * @param {{ min: number[], size: number }} box  the node's
 * @param {number} levels  sub-levels, ≤ KEY_BITS
 * @returns {NodeOrder}
 */
export function levelOrderOf(count, codec, fill, { min, size }, levels) {
	const n = count;
	const memory = arena({ what: `a node of ${n} points`, advice: 'use the octree layout' }, [
		['rows', codec.stride * n],
		['positions', 24 * n],
		['target', 4 * n],
		...orderRegions(n),
		...nodeRegions(n, codec),
	]);
	const { ptr, view } = memory;
	fill(view(Uint8Array, 'rows', codec.stride * n));
	positionsOf(memory, codec, ptr('rows'), n, 'positions');
	const used = kernels.level_order_of(
		...[ptr('positions'), n, min[0], min[1], min[2], size, levels],
		...['keys', 'keys2', 'order', 'order2', 'ranks', 'level', 'target', 'levelCounts'].map(ptr),
	);
	const source = view(Uint32Array, 'order', n);
	const target = view(Uint32Array, 'target', n);
	return {
		source,
		target,
		levelCounts: Array.from(view(Uint32Array, 'levelCounts', used)),
		columns: nodeColumns(memory, codec, ptr('rows'), source, target),
	};
}

/**
 * Rows sent to the buckets of a partition (kernels.c, bucket_rows): the decode pass's and the
 * splits'. The rows are copied into the module, their x y z made there (rows.js, rowPositions),
 * checked and bounded; then, unless one of them is not finite, sorted bucket by bucket.
 * @param {Uint8Array} rows  `count` rows of the codec
 * @param {number} count
 * @param {import('./rows.js').RowCodec} codec
 * @param {{ min: number[], size: number, bits: number } | null} cells  the partition's cells: `bits`
 *   levels below the box (null or 0 bits: every row in one bucket)
 * @param {number} exclude  a row left out (−1: none; the last row then takes its place)
 * @returns {{ nonFinite: number, value?: number, min?: number[], max?: number[],
 *   color?: { max: number, lowBits: boolean }, sorted?: Uint8Array,
 *   runs?: { key: number, end: number }[] }}  nonFinite: the first row whose x, y or z is not
 *   finite (−1: none), value: that coordinate; color: the colours' largest value and whether a
 *   low byte is set (none: 0, false)
 */
export function bucketRows(rows, count, codec, cells, exclude) {
	const n = count;
	const { stride } = codec;
	const memory = arena({ what: `sending ${n} points to buckets` }, [
		['rows', n * stride],
		['sorted', n * stride],
		['positions', 24 * n],
		['keys', 8 * n],
		['keys2', 8 * n],
		['order', 4 * n],
		['order2', 4 * n],
		['runs', 8 * n],
		['las', 6 * 8],
		['box', 6 * 8],
		['color', 2 * 4],
	]);
	const { ptr, view } = memory;
	view(Uint8Array, 'rows', n * stride).set(rows.subarray(0, n * stride));
	const nonFinite = positionsOf(memory, codec, ptr('rows'), n, 'positions', true);
	if (nonFinite >= 0)
		return {
			nonFinite: Math.floor(nonFinite / 3),
			value: view(Float64Array, 'positions', 3 * n)[nonFinite],
		};
	const box = Array.from(view(Float64Array, 'box', 6));
	const [max, low] = codec.colorAt === undefined ? [0, 0] : view(Uint32Array, 'color', 2);
	const { min, size, bits } = cells ?? { min: [0, 0, 0], size: 1, bits: 0 };
	const m = kernels.bucket_rows(
		...[ptr('positions'), n, min[0], min[1], min[2], size, bits, exclude],
		...[ptr('rows'), stride >>> 2, ptr('keys'), ptr('keys2'), ptr('order'), ptr('order2')],
		...[ptr('sorted'), ptr('runs')],
	);
	const pairs = view(Uint32Array, 'runs', 2 * m);
	const runs = [];
	for (let r = 0; r < m; r++) runs.push({ key: pairs[2 * r], end: pairs[2 * r + 1] });
	return {
		nonFinite: -1,
		min: box.slice(0, 3),
		max: box.slice(3),
		color: { max, lowBits: low !== 0 },
		sorted: view(Uint8Array, 'sorted', n * stride),
		runs,
	};
}

/**
 * The rank of each of `count` points (kernels.c, point_rank): a cell keeps its point of lowest
 * rank. `fill(rows)` writes their rows, as buildBucket's.
 * @param {number} count
 * @param {import('./rows.js').RowCodec} codec
 * @param {(rows: Uint8Array) => void} fill
 * @returns {Uint32Array} a view valid until the next task
 */
export function pointRanks(count, codec, fill) {
	const memory = arena({ what: `ranking ${count} points` }, [
		['rows', codec.stride * count],
		['positions', 24 * count],
		['ranks', 4 * count],
		['las', 6 * 8],
		['box', 6 * 8],
	]);
	const { ptr, view } = memory;
	fill(view(Uint8Array, 'rows', codec.stride * count));
	positionsOf(memory, codec, ptr('rows'), count, 'positions');
	kernels.point_ranks(ptr('positions'), count, ptr('ranks'));
	return view(Uint32Array, 'ranks', count);
}
