// The text path in headless Chromium: the same 1 M point PointSet .x3d (≈45 MB)
// through this loader, through DOMParser + split, and through X3DOM's and
// X_ITE's own loading, in the same browser. Prints MB/s for each.
//   node packages/x3d-loader/bench/text-bench-browser.js [--points 1000000] [--runs 3]
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { launchBrowser, startServer } from '@pointprops/test/harness';
import {
	ENGINE_VERSIONS,
	linkEngines,
	x3domPage,
	xitePage,
} from '@pointprops/test/harness/engines';
import { bigPointSetX3D } from './make-big-pointset.js';

const { values } = parseArgs({
	options: {
		points: { type: 'string', default: '1000000' },
		runs: { type: 'string', default: '4' },
		'skip-others': { type: 'boolean', default: false },
	},
});
const points = Number(values.points);
const runs = Number(values.runs);

const dir = await mkdtemp(join(tmpdir(), 'x3d-text-bench-'));
const text = bigPointSetX3D(points);
await writeFile(join(dir, 'big.x3d'), text);
const megabytes = Buffer.byteLength(text) / 1e6;
await linkEngines(dir);
await writeFile(
	join(dir, 'x3dom.html'),
	x3domPage({
		width: 256,
		height: 256,
		body: `<script>
window.loadInline = () => new Promise((resolve) => {
  const start = performance.now();
  const inline = document.createElement('inline');
  inline.setAttribute('url', 'big.x3d');
  inline.onload = () => requestAnimationFrame(() => requestAnimationFrame(() => resolve(performance.now() - start)));
  document.getElementById('scene').appendChild(inline);
});
</script>`,
	}),
);
await writeFile(
	join(dir, 'x_ite.html'),
	xitePage({
		width: 256,
		height: 256,
		body: `<script>
window.loadURL = async () => {
  const browser = X3D.getBrowser('#x3d');
  const start = performance.now();
  await browser.loadURL(new X3D.MFString('big.x3d'));
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  return performance.now() - start;
};
</script>`,
	}),
);

const server = await startServer({
	root: dir,
	scripts: { '/page.js': new URL('./text-bench-page.js', import.meta.url) },
});
const { browser, close } = await launchBrowser();
// The first run includes compiling the code (a cold load, as a user's first); the
// median of the later runs is the warm speed.
const report = (name, times) => {
	const warm = times.length > 1 ? times.slice(1).sort((a, b) => a - b) : times;
	const median = warm[Math.floor(warm.length / 2)];
	const rate = (ms) => (megabytes / (ms / 1000)).toFixed(0);
	console.log(
		`${name.padEnd(36)} warm ${median.toFixed(0).padStart(6)} ms ${rate(median).padStart(4)} MB/s, cold ${times[0].toFixed(0).padStart(6)} ms ${rate(times[0]).padStart(4)} MB/s`,
	);
	return median;
};
try {
	console.log(
		`file: ${points.toLocaleString()} points, ${megabytes.toFixed(1)} MB; Chromium ${await browser.version()}`,
	);
	const page = await browser.newPage();
	await page.goto(server.url);
	await page.waitForFunction(() => window.benchReady === true);
	const measure = async (name) => {
		const times = [];
		for (let run = 0; run < runs; run++)
			times.push((await page.evaluate((n, u) => window.bench[n](u), name, 'big.x3d')).ms);
		return times;
	};
	const ours = report('this loader (bytes → scene)', await measure('ours'));
	const split = report('DOMParser + split (arrays only)', await measure('domParserSplit'));
	console.log(`  → this loader is ${(split / ours).toFixed(1)}× faster than DOMParser + split`);
	await page.close();
	if (!values['skip-others']) {
		for (const [name, file, fn] of [
			[`X3DOM ${ENGINE_VERSIONS.x3dom} (Inline → first frame)`, 'x3dom.html', 'loadInline'],
			[`X_ITE ${ENGINE_VERSIONS.x_ite} (loadURL → first frame)`, 'x_ite.html', 'loadURL'],
		]) {
			const times = [];
			for (let run = 0; run < runs; run++) {
				const other = await browser.newPage();
				await other.goto(server.url + file);
				await other.waitForFunction((f) => typeof window[f] === 'function', {}, fn);
				times.push(await other.evaluate((f) => window[f](), fn));
				await other.close();
			}
			report(name, times);
		}
	}
} finally {
	await close();
	await server.close();
	await rm(dir, { recursive: true, force: true });
}
