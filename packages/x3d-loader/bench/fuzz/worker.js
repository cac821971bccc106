// Fuzz cases in a worker thread, one at a time: serves a case's files over HTTP on
// 127.0.0.1 (the same server as `localhost` is another origin), loads the entry
// with X3DLoader, and reports how it ended: loaded (with no non-finite number in
// the result) or an X3DLoadError — or what went wrong instead. Every fetch the
// loader makes is recorded, to find any outside the origin policy.
import { createServer } from 'node:http';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { parentPort, workerData } from 'node:worker_threads';
import { X3DLoader } from '../../src/index.js';
import { findNonFinite } from './check.js';
import { makeCase } from './cases.js';

const { seed } = workerData;
// A clean heap before each case, so that its peak is its own.
setFlagsFromString('--expose-gc');
const collectGarbage = runInNewContext('gc');
let made;

const requests = [];
const server = createServer((request, response) => {
	requests.push({ host: request.headers.host, path: request.url });
	const path = decodeURIComponent(new URL(request.url, 'http://x').pathname).slice(1);
	if (path === 'hang.x3d') return; // never answers
	if (path === 'redirect.x3d' && made.redirect) {
		response.writeHead(302, { location: made.redirect.replaceAll('{port}', port) });
		return response.end();
	}
	const body = made.same && path.startsWith('same/') ? made.same : made.files[path];
	if (body === undefined) {
		response.writeHead(404);
		return response.end();
	}
	response.end(typeof body === 'string' ? body : Buffer.from(body));
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const port = server.address().port;
const origin = `http://127.0.0.1:${port}`;

// Fetches outside the policy: anything but the scene's origin, data: and blob:.
const fetched = [];
const realFetch = globalThis.fetch;
globalThis.fetch = (url, init) => {
	fetched.push(String(url));
	return realFetch(url, init);
};

parentPort.on('message', async ({ index }) => {
	made = makeCase(index, seed);
	for (const [name, data] of Object.entries(made.files))
		if (typeof data === 'string') made.files[name] = data.replaceAll('{port}', port);
	requests.length = 0;
	fetched.length = 0;
	collectGarbage();
	parentPort.postMessage(await runCase());
});
parentPort.postMessage({ ready: true });

async function runCase() {
	const base = (() => {
		const { heapUsed, external, arrayBuffers } = process.memoryUsage();
		return heapUsed + external + arrayBuffers;
	})();
	const started = performance.now();
	let outcome;
	let detail;
	let peak = 0;
	let loadMs;
	const sampler = setInterval(() => {
		const { heapUsed, external, arrayBuffers } = process.memoryUsage();
		peak = Math.max(peak, heapUsed + external + arrayBuffers);
	}, 20);
	try {
		const loader = new X3DLoader();
		if (made.options) loader.setOptions(made.options);
		const result = await loader.loadAsync(`${origin}/${made.entry}`);
		loadMs = performance.now() - started; // the load's own time: the checks below are not the loader's
		const problems = findNonFinite(result);
		outcome = problems.length ? 'non-finite' : 'loaded';
		detail = problems.slice(0, 3).join('; ');
		const unpositioned = result.warnings.find(
			(w) => w.line !== undefined && !(Number.isInteger(w.line) && Number.isInteger(w.column)),
		);
		if (!problems.length && unpositioned) {
			outcome = 'bad warning';
			detail = String(unpositioned);
		}
	} catch (error) {
		if (error?.name === 'X3DLoadError' && /^THREE\.X3DLoader: \S+/.test(error.message)) {
			outcome = 'X3DLoadError';
			detail = error.message.slice(0, 200);
		} else {
			outcome = 'crash';
			detail = `${error?.name}: ${String(error?.stack ?? error).slice(0, 400)}`;
		}
	}
	const ms = loadMs ?? performance.now() - started;
	clearInterval(sampler);
	{
		const { heapUsed, external, arrayBuffers } = process.memoryUsage();
		peak = Math.max(peak, heapUsed + external + arrayBuffers);
	}
	const outside = fetched.filter((url) => {
		if (/^(data|blob):/i.test(url)) return false;
		try {
			return new URL(url).origin !== origin;
		} catch {
			return true;
		}
	});
	if (outside.length && !made.options?.allowedOrigins) {
		outcome = 'policy';
		detail = `fetched outside the policy: ${outside.slice(0, 3).join(' ')}`;
	}
	const strangers = requests.filter((r) => r.host !== `127.0.0.1:${port}`);
	if (strangers.length && !made.options?.allowedOrigins) {
		outcome = 'policy';
		detail = `request for another origin: ${strangers[0].host}${strangers[0].path}`;
	}
	return { outcome, detail, ms, peak: peak - base };
}
