#!/usr/bin/env node
// x3d-pack's targets, printed (never asserted):
//  1. level order quality: the share of cells a node covers that a 10 % prefix
//     of it covers (level order, against a random shuffle and the scan order);
//  2. end-to-end LAZ → X3D throughput against decoding the same LAZ alone,
//     with the same decoder (laz-perf) on the same worker threads;
//  3. peak RSS at 10 M and 50 M points (a child process per size).
// The big inputs are the Autzen sample tiled and jittered (make-tiled.py,
// laspy + lazrs), written once into <tmp>/x3d-pack-bench.
//
//   node packages/x3d-pack/bench/bench.js [--sizes 10,50] [--only quality|throughput|rss] [--repeats 3]
import { execFileSync } from 'node:child_process';
import {
	existsSync,
	mkdirSync,
	mkdtempSync,
	readdirSync,
	readFileSync,
	rmSync,
	statSync,
} from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { pack } from '../src/index.js';
import { openInput } from '../src/inputs/open.js';
import { decodeChunk } from '../src/inputs/decode.js';
import { allocateColumns, columnSpecs } from '../src/columns.js';
import { WorkerPool } from '../src/pool.js';

const here = fileURLToPath(new URL('.', import.meta.url));
const autzen = join(here, '../../../test/fixtures/las/autzen_trim.laz');
const { values } = parseArgs({
	options: {
		sizes: { type: 'string', default: '10,50' },
		only: { type: 'string' },
		repeats: { type: 'string', default: '3' },
	},
});
const sizes = values.sizes.split(',').map((s) => Number(s) * 1e6);
const run = (part) => !values.only || values.only === part;
const workers = availableParallelism();
const big = join(tmpdir(), 'x3d-pack-bench');
const m = (n) => `${(n / 1e6).toFixed(2)} M`;

console.log(`x3d-pack bench: ${workers} worker threads, Node ${process.version}\n`);

/** Autzen's points in memory, with their scan-order index as an attribute. */
async function autzenInMemory() {
	const info = await openInput(autzen);
	const specs = columnSpecs(info.schema);
	const all = allocateColumns(specs, info.pointCount);
	for (const chunk of info.chunks) {
		const columns = await decodeChunk(info.source, chunk, specs);
		for (const s of specs) all.arrays[s.key].set(columns.arrays[s.key], chunk.first * s.components);
	}
	const colors = Uint8Array.from(all.arrays.color);
	const index = Uint32Array.from({ length: info.pointCount }, (_, i) => i);
	return { positions: all.arrays.position, colors, index, count: info.pointCount };
}

function shuffled(indices, seed = 7) {
	const out = Uint32Array.from(indices);
	let s = seed;
	for (let i = out.length - 1; i > 0; i--) {
		s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
		const j = s % (i + 1);
		[out[i], out[j]] = [out[j], out[i]];
	}
	return out;
}

/** Distinct cells of `cell` (over `min`) that the first `prefix` points of `order` fall in. */
function cells(positions, order, prefix, min, cell, columns) {
	const seen = new Set();
	for (let j = 0; j < prefix; j++) {
		const i = order[j] * 3;
		seen.add(
			Math.floor((positions[i] - min[0]) / cell) * 2 ** 34 +
				Math.floor((positions[i + 1] - min[1]) / cell) * 2 ** 17 +
				(columns ? 0 : Math.floor((positions[i + 2] - min[2]) / cell)),
		);
	}
	return seen.size;
}

/** columns: cells are (x, y) columns, as for airborne LiDAR maps; else cubes. */
function coverage(positions, order, min, cell, columns = false) {
	const full = cells(positions, order, order.length, min, cell, columns);
	return cells(positions, order, Math.ceil(order.length * 0.1), min, cell, columns) / full;
}

/**
 * A node's `index` attribute: the first block of its attribute file (the only attribute here),
 * one Uint32 per point of its positions file. (Not `readFileSync(f).buffer`: a file under 4 KiB
 * is read into Node's shared pool, whose ArrayBuffer holds other bytes too.)
 */
function readIndex(dir, name) {
	const count = statSync(join(dir, `${name}.pos.bin`)).size / 6;
	const bytes = readFileSync(join(dir, `${name}.att.bin`));
	return new Uint32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + count * 4));
}

const pct = (v) => `${(v * 100).toFixed(1)} %`;

async function quality() {
	console.log(
		'1. Level order quality (Autzen, 110,000 points): cells a 10 % prefix covers / cells the whole covers',
	);
	const cloud = await autzenInMemory();
	const out = mkdtempSync(join(tmpdir(), 'x3d-pack-quality-'));
	try {
		// The whole cloud as one buffer (the single layout), 10-ft cells as in DESIGN §7.
		const single = await pack(
			{ positions: cloud.positions, colors: cloud.colors, attributes: { index: cloud.index } },
			{ output: join(out, 'single'), layout: 'single' },
		);
		const levelOrder = readIndex(join(out, 'single/n'), 'r');
		const min = [0, 1, 2].map((k) => single.cube.min[k] + single.origin[k]);
		const scan = Uint32Array.from({ length: cloud.count }, (_, i) => i);
		const rows = [
			[
				'the whole cloud, 10-ft cubes',
				...[levelOrder, shuffled(scan), scan].map((o) => coverage(cloud.positions, o, min, 10)),
			],
			[
				'the whole cloud, 10-ft (x, y) columns',
				...[levelOrder, shuffled(scan), scan].map((o) =>
					coverage(cloud.positions, o, min, 10, true),
				),
			],
		];
		// The octree's nodes (≥ 1000 points), weighted by points, on grids of 1, 2 and 4 × the node's spacing.
		const tree = await pack(
			{ positions: cloud.positions, colors: cloud.colors, attributes: { index: cloud.index } },
			{ output: join(out, 'octree') },
		);
		const cubeMin = [0, 1, 2].map((k) => tree.cube.min[k] + tree.origin[k]);
		for (const factor of [1, 2, 4]) {
			const sums = [0, 0, 0];
			let weight = 0;
			let nodes = 0;
			for (const file of readdirSync(join(out, 'octree/n')).filter((f) => f.endsWith('.att.bin'))) {
				const name = file.split('.')[0];
				const order = readIndex(join(out, 'octree/n'), name);
				if (order.length < 1000) continue;
				const depth = name.length - 1;
				const cell = (tree.spacing / 2 ** depth) * factor;
				const byScan = Uint32Array.from(order).sort();
				[order, shuffled(order), byScan].forEach(
					(o, k) => (sums[k] += coverage(cloud.positions, o, cubeMin, cell) * order.length),
				);
				weight += order.length;
				nodes++;
			}
			rows.push([
				`octree nodes (${nodes}), grid ${factor} × node spacing`,
				...sums.map((s) => s / weight),
			]);
		}
		console.log(
			`   ${'where'.padEnd(44)} ${'level'.padStart(8)} ${'random'.padStart(8)} ${'scan'.padStart(8)}`,
		);
		for (const [what, ...v] of rows)
			console.log(`   ${what.padEnd(44)} ${v.map((x) => pct(x).padStart(8)).join(' ')}`);
		console.log(
			'   (an inner node holds one point per cell of its spacing, so at 1 × spacing any 10 % prefix covers 10 %;',
		);
		console.log(
			"    the target, ≥ 85 %, is for cells that hold many points: the whole cloud at 10 ft, or 4 × a node's spacing)\n",
		);
	} finally {
		rmSync(out, { recursive: true, force: true });
	}
}

function bigInput(points) {
	mkdirSync(big, { recursive: true });
	const file = join(big, `autzen-${points / 1e6}M.laz`);
	if (!existsSync(file)) {
		console.log(`   writing ${file} (tiled, jittered Autzen; laspy + lazrs) …`);
		execFileSync(
			'python3',
			[join(here, 'make-tiled.py'), autzen, `${file}.partial`, String(points)],
			{ stdio: 'inherit' },
		);
		execFileSync('mv', [`${file}.partial`, file]);
	}
	return file;
}

/** CPU seconds of the whole process (every thread) since `from` (process.cpuUsage()). */
const cpuSeconds = (from) => {
	const { user, system } = process.cpuUsage(from);
	return (user + system) / 1e6;
};

/**
 * Decoding alone, measured two ways: as a whole run (from opening the input to the workers'
 * end, as pack is measured), and its decode tasks only (the workers already started).
 */
async function decodeOnly(file) {
	const runStarted = performance.now();
	const runCpu = process.cpuUsage();
	const info = await openInput(file);
	const pool = new WorkerPool(workers);
	let tasks;
	let decodeSeconds; // the decode tasks', summed over the workers
	try {
		await pool.broadcast('init', {
			source: info.source,
			schema: info.schema,
			attributeFiles: {},
			spillDir: tmpdir(),
			ancestorDir: tmpdir(),
			outDir: tmpdir(),
			origin: [0, 0, 0],
		});
		const started = performance.now();
		const cpu = process.cpuUsage();
		const done = await Promise.all(info.chunks.map((chunk) => pool.run('decodeOnly', { chunk })));
		decodeSeconds = done.reduce((sum, r) => sum + r.seconds, 0);
		tasks = {
			rate: info.pointCount / ((performance.now() - started) / 1000),
			cpu: cpuSeconds(cpu) / info.pointCount,
		};
	} finally {
		await pool.close();
	}
	const seconds = (performance.now() - runStarted) / 1000;
	return {
		rate: info.pointCount / seconds,
		cpu: cpuSeconds(runCpu) / info.pointCount,
		tasks,
		share: decodeSeconds / (workers * seconds),
	};
}

/**
 * Decode alone and LAZ → X3D, `repeats` pairs, alternating (a change in the load of shared cores
 * then falls on both sides of a pair): each pair's ratios, and their medians.
 */
async function throughput(points, repeats) {
	console.log(
		`2. Throughput, ${m(points)} point LAZ, ${workers} workers (decode is the floor), ${repeats} pair${repeats > 1 ? 's' : ''} of runs, alternating`,
	);
	const file = bigInput(points);
	const us = (s) => `${(s * 1e6).toFixed(2)} µs`;
	const pairs = [];
	let report;
	for (let r = 0; r < repeats; r++) {
		const decode = await decodeOnly(file);
		const out = mkdtempSync(join(tmpdir(), 'x3d-pack-throughput-'));
		try {
			const started = performance.now();
			const cpu = process.cpuUsage();
			report = await pack(file, { output: join(out, 'o'), workers, stageTimes: true });
			const seconds = (performance.now() - started) / 1000;
			const rate = points / seconds;
			const perPoint = cpuSeconds(cpu) / points;
			pairs.push({
				wall: rate / decode.rate,
				cpu: decode.cpu / perPoint,
				tasksWall: rate / decode.tasks.rate,
				tasksCpu: decode.tasks.cpu / perPoint,
				// Each run's decode tasks' time over all its workers' time, and their quotient.
				share: report.stageTimes.decode / (workers * seconds),
				decodeShare: decode.share,
				shares: report.stageTimes.decode / (workers * seconds) / decode.share,
			});
			console.log(
				`   pair ${r + 1}: decode only (laz-perf, the records), a whole run ${m(decode.rate)} points/s, CPU ${us(decode.cpu)} per point; its decode tasks alone ${m(decode.tasks.rate)} points/s, CPU ${us(decode.tasks.cpu)}`,
			);
			console.log(
				`           LAZ → X3D, end to end ${m(rate)} points/s, CPU ${us(perPoint)} per point (decode + spill ${report.seconds.decode.toFixed(1)} s, build ${report.seconds.build.toFixed(1)} s, ${report.nodes} nodes)`,
			);
			console.log(
				`           ratio ${pairs[r].wall.toFixed(2)} × by wall time, ${pairs[r].cpu.toFixed(2)} × by CPU time (to the decode tasks alone: ${pairs[r].tasksWall.toFixed(2)} ×, ${pairs[r].tasksCpu.toFixed(2)} ×)`,
			);
			console.log(
				`           decoding's share of each run: ${pairs[r].share.toFixed(3)} of LAZ → X3D's, ${pairs[r].decodeShare.toFixed(3)} of decoding alone's; quotient ${pairs[r].shares.toFixed(3)} ×`,
			);
		} finally {
			rmSync(out, { recursive: true, force: true });
		}
	}
	const median = (values) => {
		const v = [...values].sort((a, b) => a - b);
		return v.length % 2 ? v[(v.length - 1) / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
	};
	const med = (key) => median(pairs.map((p) => p[key])).toFixed(2);
	console.log(
		`   ratio, median of ${repeats}: ${med('wall')} × by wall time, ${med('cpu')} × by CPU time, both runs whole (target ≥ 0.7;`,
	);
	console.log(
		`   to the decode tasks alone, without the decoding run's start and end: ${med('tasksWall')} × by wall, ${med('tasksCpu')} × by CPU;`,
	);
	console.log(
		'   on shared cores the CPU ratio is the steadier one: it is what the wall ratio would be on idle cores if every core is busy)',
	);
	console.log(
		`   decoding's share of each run, medians: ${med('share')} of LAZ → X3D's, ${med('decodeShare')} of decoding alone's; their quotient ${median(pairs.map((p) => p.shares)).toFixed(3)} ×`,
	);
	console.log(
		"   (a run's decode tasks' time over its workers × its wall time, each measured within one run: the quotient is the ratio by wall time with the decoding's speed made",
	);
	console.log(
		"   the same in both runs, so that a change in the shared cores' speed from one run to the next does not move it; the one to read on a busy machine)",
	);
	console.log(
		"   where the workers' time goes (stageTimes, the last run), µs of a worker thread per point:",
	);
	for (const [step, seconds] of Object.entries(report.stageTimes))
		console.log(`     ${step.padEnd(52)} ${us(seconds / points).padStart(9)}`);
	console.log('');
}

function rss(points) {
	const file = bigInput(points);
	const out = mkdtempSync(join(tmpdir(), 'x3d-pack-rss-'));
	try {
		const text = execFileSync(
			process.execPath,
			[join(here, 'rss-child.js'), file, join(out, 'o'), String(workers)],
			{ encoding: 'utf8' },
		);
		return JSON.parse(text);
	} finally {
		rmSync(out, { recursive: true, force: true });
	}
}

if (run('quality')) await quality();
if (run('throughput')) await throughput(sizes[0], Math.max(1, Number(values.repeats)));
if (run('rss')) {
	console.log('3. Peak RSS (main thread and workers: one process), a child process per size');
	for (const points of sizes) {
		const r = rss(points);
		console.log(
			`   ${m(points).padStart(8)} points: peak RSS ${(r.maxRSS / 1024).toFixed(0)} MB, ${r.seconds.toFixed(1)} s, ${m(points / r.seconds)} points/s, ${r.nodes} nodes, largest bucket ${m(r.largestBucket)} points (target < 1.5 GB, flat)`,
		);
	}
}
