// Renders the viewer's default scene in headless Chromium into docs/screenshot.png
// (the README's picture):  node apps/viewer/scripts/screenshot.js [--width 1200 --height 700]
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { build } from 'vite';
import { launchBrowser, startServer } from '@pointprops/test/harness';

const { values } = parseArgs({
	options: {
		width: { type: 'string', default: '1200' },
		height: { type: 'string', default: '700' },
	},
});
const viewerDir = fileURLToPath(new URL('..', import.meta.url));
const output = fileURLToPath(new URL('../../../docs/screenshot.png', import.meta.url));

const outDir = await mkdtemp(join(tmpdir(), 'viewer-shot-'));
await build({
	root: viewerDir,
	configFile: join(viewerDir, 'vite.config.js'),
	logLevel: 'warn',
	build: { outDir, emptyOutDir: true },
});
const server = await startServer({
	root: outDir,
	html: await readFile(join(outDir, 'index.html'), 'utf8'),
});
const { browser, close } = await launchBrowser();
try {
	const page = await browser.newPage();
	await page.setViewport({ width: Number(values.width), height: Number(values.height) });
	await page.goto(server.url, { waitUntil: 'load' });
	await page.waitForFunction(() => window.viewerReady === true, { timeout: 120_000 });
	await page.evaluate(() => window.viewer.view.render());
	await page.screenshot({ path: output });
	console.log(`wrote ${output}`);
} finally {
	await close();
	await server.close();
	await rm(outDir, { recursive: true, force: true });
}
