// One pack in its own process, for the bench: prints its peak RSS (KiB, worker threads included).
import { pack } from '../src/index.js';

const [file, output, workers] = process.argv.slice(2);
const started = performance.now();
const report = await pack(file, { output, workers: Number(workers) });
const seconds = (performance.now() - started) / 1000;
console.log(
	JSON.stringify({
		maxRSS: process.resourceUsage().maxRSS,
		seconds,
		nodes: report.nodes,
		largestBucket: report.largestBucket,
	}),
);
