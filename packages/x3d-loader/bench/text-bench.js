// The text path: a 1 M point PointSet .x3d (≈45 MB) from bytes to a drawable
// three.js scene, in Node. Prints MB/s, the time per stage and peak memory.
//   node packages/x3d-loader/bench/text-bench.js [--points 1000000] [--runs 5]
import { spawnSync } from 'node:child_process';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { X3DLoader } from '../src/index.js';
import { bigPointSetX3D } from './make-big-pointset.js';

const { values } = parseArgs({
	options: {
		points: { type: 'string', default: '1000000' },
		runs: { type: 'string', default: '5' },
	},
});
const points = Number(values.points);
const runs = Number(values.runs);

const text = bigPointSetX3D(points);
const bytes = new TextEncoder().encode(text);
const megabytes = bytes.byteLength / 1e6;
console.log(`file: ${points.toLocaleString()} points, ${megabytes.toFixed(1)} MB`);

const times = [];
let result;
for (let run = 0; run < runs; run++) {
	const start = performance.now();
	result = await new X3DLoader().parse(bytes.buffer);
	times.push(performance.now() - start);
}
// The first run includes compiling the code (a cold load); the median of the others is the warm speed.
const warm = times.slice(1).sort((a, b) => a - b);
const median = warm[Math.floor(warm.length / 2)];
const rate = (ms) => (megabytes / (ms / 1000)).toFixed(0);
console.log(
	`end to end (bytes → scene): warm median ${median.toFixed(0)} ms = ${rate(median)} MB/s, cold (first run) ${times[0].toFixed(0)} ms = ${rate(times[0])} MB/s`,
);
console.log(
	`points drawn: ${result.stats.points.toLocaleString()}, GPU bytes ${result.stats.gpuBytes.toLocaleString()}`,
);

// Stages, measured on their own.
const decodeStart = performance.now();
const decoded = new TextDecoder().decode(bytes);
const decodeMs = performance.now() - decodeStart;
const loader = new X3DLoader();
const parseStart = performance.now();
loader.parseDocument(
	decoded,
	'bench.x3d',
	new (await import('../src/core/diagnostics.js')).Diagnostics(),
);
const parseMs = performance.now() - parseStart;
console.log(
	`stages: UTF-8 decode ${decodeMs.toFixed(0)} ms, parse to node tree ${parseMs.toFixed(0)} ms, build ${(median - decodeMs - parseMs).toFixed(0)} ms`,
);

// Peak memory, in a fresh process that holds only the file's bytes before parsing.
const file = join(await mkdtemp(join(tmpdir(), 'x3d-mem-')), 'big.x3d');
await writeFile(file, bytes);
const child = spawnSync(
	process.execPath,
	['--expose-gc', fileURLToPath(new URL('./text-memory.js', import.meta.url)), file],
	{ encoding: 'utf8' },
);
process.stdout.write(child.stdout + child.stderr);
await rm(dirname(file), { recursive: true, force: true });
