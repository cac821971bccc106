// The viewer app built with Vite and opened in headless Chromium, for browser
// tests of its tools: build, serve, open, and drive its lil-gui controls.
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchBrowser, startServer } from '@pointprops/test/harness';

export const VIEWER_DIR = fileURLToPath(new URL('../../apps/viewer/', import.meta.url));

/** Builds the viewer, serves the build and opens it at `width` × `height`; waits for the first scene. */
export async function openViewer({ width = 320, height = 240 } = {}) {
	const vitePath = createRequire(join(VIEWER_DIR, 'package.json')).resolve('vite');
	const { build } = await import(pathToFileURL(vitePath).href);
	const outDir = await mkdtemp(join(tmpdir(), 'pointprops-viewer-'));
	await build({
		root: VIEWER_DIR,
		configFile: join(VIEWER_DIR, 'vite.config.js'),
		logLevel: 'warn',
		build: { outDir, emptyOutDir: true },
	});
	const server = await startServer({
		root: outDir,
		html: await readFile(join(outDir, 'index.html'), 'utf8'),
	});
	const launched = await launchBrowser();
	const page = await launched.browser.newPage();
	const errors = [];
	page.on('pageerror', (error) => errors.push(String(error?.stack ?? error)));
	await page.setViewport({ width, height });
	await page.goto(server.url, { waitUntil: 'load' });
	await page.waitForFunction(() => window.viewerReady === true, { timeout: 60_000 });
	return {
		page,
		errors,
		async close() {
			await launched.close();
			await server.close();
			await rm(outDir, { recursive: true, force: true });
		},
		/** Renders now and reads the canvas back (RGBA8, top row first, base64). */
		read: () =>
			page.evaluate(() => {
				const { view } = window.viewer;
				view.render();
				const gl = view.renderer.getContext();
				const w = gl.drawingBufferWidth;
				const h = gl.drawingBufferHeight;
				const bottomUp = new Uint8Array(w * h * 4);
				gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
				let binary = '';
				for (let y = h - 1; y >= 0; y--)
					binary += String.fromCharCode(...bottomUp.subarray(y * w * 4, (y + 1) * w * 4));
				return { width: w, height: h, data: btoa(binary) };
			}),
		/** Sets a lil-gui controller found by its label, as a user would. */
		set: (label, value) =>
			page.evaluate(
				(name, newValue) => {
					const row = [...document.querySelectorAll('.lil-controller')].find(
						(controller) => controller.querySelector('.lil-name')?.textContent === name,
					);
					if (!row) throw new Error(`no control named ${name}`);
					const select = row.querySelector('select');
					if (select) {
						select.selectedIndex = [...select.options].findIndex((o) => o.textContent === newValue);
						if (select.selectedIndex < 0) throw new Error(`${name} has no option ${newValue}`);
						select.dispatchEvent(new Event('change'));
						return;
					}
					const input = row.querySelector('input');
					if (input.type === 'checkbox') {
						input.checked = newValue;
						input.dispatchEvent(new Event('change'));
						return;
					}
					input.value = String(newValue);
					input.dispatchEvent(new Event('input'));
				},
				label,
				value,
			),
	};
}
