// The hostile-scene fuzz campaign: seeded cases in six families (see cases.js),
// each loaded in a worker thread with a timeout and a memory bound, then a table
// per family of how the cases ended. Workers run cases one after the other (a
// fresh worker per case would cost more than most cases); a case that times out
// or kills its worker gets the worker replaced. Memory is each case's peak of
// heap + external + array buffers over what the worker held before it.
//   node packages/x3d-loader/bench/fuzz/fuzz.js [--cases 10000] [--seed 1] [--workers 2] [--timeout 5000] [--family values]
// A case passes when it loads (no NaN or Infinity in the result, warnings
// positioned) or fails with an X3DLoadError, within the timeout and within
// 10 × its input + 200 MB, fetching nothing outside the origin policy.
import { Worker } from 'node:worker_threads';
import { parseArgs } from 'node:util';
import { FAMILIES, inputBytes, makeCase } from './cases.js';

/**
 * Runs cases [from, from + count) of a seed; calls onResult for each.
 * @returns {Promise<object[]>} one result per case
 */
export async function runCampaign({
	count,
	seed = 1,
	workers = 2,
	timeout = 5000,
	families = FAMILIES,
	from = 0,
	onResult,
}) {
	const indices = [];
	for (let i = from; indices.length < count; i++)
		if (families.includes(FAMILIES[i % FAMILIES.length])) indices.push(i);
	const results = [];
	let next = 0;
	const runOne = async () => {
		let worker = null;
		while (next < indices.length) {
			const index = indices[next++];
			const made = makeCase(index, seed);
			const bound = 10 * inputBytes(made) + 200e6;
			worker ??= await startWorker(seed);
			const result = await runInWorker(worker, index, timeout);
			if (result.stopped) worker = null; // timed out or died: a fresh worker for the next case
			Object.assign(result, { index, family: made.family, name: made.name.slice(0, 120), bound });
			if (
				(result.outcome === 'loaded' || result.outcome === 'X3DLoadError') &&
				result.peak > bound
			) {
				result.detail = `peak ${(result.peak / 1e6).toFixed(0)} MB over ${(bound / 1e6).toFixed(0)} MB`;
				result.outcome = 'memory';
			}
			results.push(result);
			onResult?.(result);
		}
		worker?.terminate();
	};
	await Promise.all(Array.from({ length: workers }, runOne));
	return results.sort((a, b) => a.index - b.index);
}

/** A worker that runs cases one after the other (its heap capped at 4 GiB; each case's own peak is measured). */
function startWorker(seed) {
	return new Promise((resolve, reject) => {
		const worker = new Worker(new URL('./worker.js', import.meta.url), {
			workerData: { seed },
			resourceLimits: {
				maxOldGenerationSizeMb: 4096,
				maxYoungGenerationSizeMb: 64,
				stackSizeMb: 4,
			},
		});
		worker.once('message', () => resolve(worker));
		worker.once('error', reject);
	});
}

function runInWorker(worker, index, timeout) {
	return new Promise((resolve) => {
		const started = performance.now();
		let settled = false;
		const finish = (result, stop = false) => {
			if (settled) return;
			settled = true;
			clearTimeout(timer);
			worker.off('message', onMessage);
			worker.off('error', onError);
			worker.off('exit', onExit);
			if (stop) worker.terminate();
			resolve({ ...result, stopped: stop });
		};
		// The load's own time is judged against the timeout; a hung case is stopped after twice it.
		const timer = setTimeout(
			() =>
				finish(
					{ outcome: 'timeout', detail: `no end within ${2 * timeout} ms`, ms: 2 * timeout },
					true,
				),
			2 * timeout,
		);
		const onMessage = (message) => {
			if (message.ms > timeout)
				finish({ ...message, outcome: 'timeout', detail: `${message.ms.toFixed(0)} ms` });
			else finish(message);
		};
		const onError = (error) => {
			const memory = /memory|heap/i.test(String(error?.code ?? '') + String(error?.message));
			finish(
				{
					outcome: memory ? 'memory' : 'crash',
					detail: String(error?.stack ?? error).slice(0, 300),
					ms: performance.now() - started,
				},
				true,
			);
		};
		const onExit = (code) =>
			finish(
				{ outcome: 'crash', detail: `worker exited with ${code}`, ms: performance.now() - started },
				true,
			);
		worker.on('message', onMessage);
		worker.on('error', onError);
		worker.on('exit', onExit);
		worker.postMessage({ index });
	});
}

const PASS = ['loaded', 'X3DLoadError'];
const FAILS = ['crash', 'non-finite', 'bad warning', 'timeout', 'memory', 'policy'];

/** The table of a campaign: a row per family, and the failures listed. */
export function formatTable(results) {
	const rows = [];
	const header = ['family', 'cases', 'loaded', 'X3DLoadError', ...FAILS, 'median ms', 'max ms'];
	for (const family of [...FAMILIES, 'all']) {
		const mine = results.filter((r) => family === 'all' || r.family === family);
		if (!mine.length) continue;
		const times = mine.map((r) => r.ms).sort((a, b) => a - b);
		const countOf = (outcome) => mine.filter((r) => r.outcome === outcome).length;
		rows.push([
			family,
			mine.length,
			...PASS.map(countOf),
			...FAILS.map(countOf),
			times[times.length >> 1].toFixed(0),
			times[times.length - 1].toFixed(0),
		]);
	}
	const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
	const line = (cells) => `| ${cells.map((c, i) => String(c).padStart(widths[i])).join(' | ')} |`;
	const out = [
		line(header),
		`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`,
		...rows.map(line),
	];
	const failures = results.filter((r) => !PASS.includes(r.outcome));
	for (const failure of failures.slice(0, 40))
		out.push(
			`  #${failure.index} ${failure.family} ${failure.outcome}: ${failure.name} — ${failure.detail}`,
		);
	return out.join('\n');
}

if (import.meta.url === `file://${process.argv[1]}`) {
	const { values } = parseArgs({
		options: {
			cases: { type: 'string', default: '10000' },
			seed: { type: 'string', default: '1' },
			workers: { type: 'string', default: '2' },
			timeout: { type: 'string', default: '5000' },
			family: { type: 'string', multiple: true },
			from: { type: 'string', default: '0' },
		},
	});
	const count = Number(values.cases);
	let done = 0;
	const started = performance.now();
	const results = await runCampaign({
		count,
		seed: Number(values.seed),
		workers: Number(values.workers),
		timeout: Number(values.timeout),
		families: values.family ?? FAMILIES,
		from: Number(values.from),
		onResult: (result) => {
			done++;
			if (!PASS.includes(result.outcome))
				console.log(
					`#${result.index} ${result.family} ${result.outcome}: ${result.name} — ${result.detail}`,
				);
			if (done % 500 === 0)
				console.error(`${done}/${count} in ${((performance.now() - started) / 1000).toFixed(0)} s`);
		},
	});
	console.log(
		`\n${count} cases, seed ${values.seed}, ${values.workers} workers, timeout ${values.timeout} ms, ${((performance.now() - started) / 1000).toFixed(0)} s`,
	);
	console.log(formatTable(results));
}
