// Peak memory of one load, run by text-bench.js in a fresh process:
//   node --expose-gc text-memory.js big.x3d
// The process first holds only the file's bytes; the peak resident size during
// the load, minus that, is what loading costs.
import { readFileSync } from 'node:fs';
import { X3DLoader } from '../src/index.js';

const bytes = readFileSync(process.argv[2]);
globalThis.gc?.();
const baseline = Math.max(process.memoryUsage().rss, process.resourceUsage().maxRSS * 1024);
const result = await new X3DLoader().parse(bytes);
const peak = process.resourceUsage().maxRSS * 1024;
const { heapUsed, arrayBuffers } = process.memoryUsage();
const finalArrays = result.stats.gpuBytes;
const growth = peak - baseline;
const budget = 2 * bytes.byteLength + finalArrays;
const mb = (n) => `${(n / 1e6).toFixed(0)} MB`;
console.log(
	`memory: peak RSS grew ${mb(growth)} while loading a ${mb(bytes.byteLength)} file (final typed arrays ${mb(finalArrays)}; ` +
		`after the load: JS heap ${mb(heapUsed)}, array buffers ${mb(arrayBuffers)} incl. the file); ` +
		`budget 2 × file + final arrays = ${mb(budget)} → ${growth <= budget ? 'within' : 'OVER'} budget`,
);
