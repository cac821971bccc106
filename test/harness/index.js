// The browser harness every package's browser tests use (and the bench):
// headless Chromium on SwiftShader, a page served on 127.0.0.1 from a free
// port whose script is bundled on the fly with esbuild, and pixel read-back.
// One browser per test file: call openHarness in beforeAll, close in afterAll.
import { createServer } from 'node:http';
import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { findBrowser } from './find-browser.js';

export { findBrowser, BrowserNotFoundError, INSTALL_HINT } from './find-browser.js';
export { Pixels } from './pixels.js';

/** The flags of docs/design.md §5: WebGL2 through SwiftShader, no network chatter. */
export const CHROMIUM_FLAGS = [
	'--headless=new',
	'--no-sandbox',
	'--enable-unsafe-swiftshader',
	'--use-angle=swiftshader',
	'--disable-background-networking',
	'--disable-component-update',
	'--disable-sync',
	'--no-first-run',
	'--disable-dev-shm-usage',
];
/** Added for frame timing: frames are not held back by vsync. */
export const UNCAPPED_FLAGS = ['--disable-gpu-vsync', '--disable-frame-rate-limit'];

const CONTENT_TYPES = {
	'.html': 'text/html; charset=utf-8',
	'.js': 'text/javascript; charset=utf-8',
	'.css': 'text/css; charset=utf-8',
	'.json': 'application/json',
	'.x3d': 'model/x3d+xml',
	'.xhtml': 'application/xhtml+xml',
	'.png': 'image/png',
	'.jpg': 'image/jpeg',
	'.jpeg': 'image/jpeg',
	'.gif': 'image/gif',
	'.svg': 'image/svg+xml',
	'.bin': 'application/octet-stream',
	'.gz': 'application/gzip',
};

/**
 * Launches headless Chromium with the SwiftShader flags and a fresh profile.
 * @param {{ uncapped?: boolean, args?: string[] }} [options]
 */
export async function launchBrowser(options = {}) {
	const { default: puppeteer } = await import('puppeteer');
	const { path } = await findBrowser();
	const userDataDir = await mkdtemp(join(tmpdir(), 'pointprops-chromium-'));
	const args = [
		...CHROMIUM_FLAGS,
		...(options.uncapped ? UNCAPPED_FLAGS : []),
		...(options.args ?? []),
	];
	let browser;
	try {
		browser = await puppeteer.launch({
			executablePath: path,
			headless: true,
			args,
			userDataDir,
			protocolTimeout: 600_000,
		});
	} catch (error) {
		await rm(userDataDir, { recursive: true, force: true });
		throw new Error(`Chromium at ${path} did not start: ${error.message}`, { cause: error });
	}
	return {
		browser,
		executablePath: path,
		async close() {
			await browser.close().catch(() => {});
			await rm(userDataDir, { recursive: true, force: true }).catch(() => {});
		},
	};
}

/**
 * Serves `root` (fixtures, data) and bundled page scripts on 127.0.0.1 at a free port.
 * @param {{ root?: string, scripts?: Record<string, string>, html?: string, minify?: boolean }} options
 *   scripts maps a URL path (e.g. '/page.js') to the module file esbuild bundles for it;
 *   minify: bundles as a site would ship them (minified, no source map), for load times.
 */
export async function startServer({ root, scripts = {}, html, minify = false } = {}) {
	// Bundle up front, so that a script that does not build fails here, with esbuild's message.
	const bundles = new Map();
	for (const [urlPath, file] of Object.entries(scripts))
		bundles.set(urlPath, await bundleModule(file, { minify }));
	const bundle = (urlPath) => bundles.get(urlPath);
	const rootDir = root ? resolve(root) : undefined;
	const server = createServer(async (request, response) => {
		try {
			const url = new URL(request.url, 'http://127.0.0.1');
			const path = decodeURIComponent(url.pathname);
			if (path === '/' || path === '/index.html') {
				return send(
					response,
					200,
					CONTENT_TYPES['.html'],
					html ?? defaultHtml(Object.keys(scripts)),
				);
			}
			if (scripts[path]) return send(response, 200, CONTENT_TYPES['.js'], await bundle(path));
			if (rootDir) {
				const file = normalize(join(rootDir, path));
				if (file.startsWith(rootDir + sep)) {
					const body = await readFile(file).catch(() => undefined);
					if (body) {
						return send(
							response,
							200,
							CONTENT_TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
							body,
						);
					}
				}
			}
			send(response, 404, 'text/plain', `not found: ${path}`);
		} catch (error) {
			send(response, 500, 'text/plain', String(error?.stack ?? error));
		}
	});
	await new Promise((done, fail) => {
		server.once('error', fail);
		server.listen(0, '127.0.0.1', done);
	});
	const { port } = server.address();
	return {
		url: `http://127.0.0.1:${port}/`,
		close: () => new Promise((done) => server.close(() => done())),
	};
}

function send(response, status, type, body) {
	response.writeHead(status, { 'content-type': type, 'cache-control': 'no-store' });
	response.end(body);
}

function defaultHtml(scriptPaths) {
	const tags = scriptPaths.map((p) => `<script type="module" src="${p}"></script>`).join('\n');
	return `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>pointprops harness</title>
<style>html,body{margin:0;background:#000}canvas{display:block}</style></head><body>${tags}</body></html>`;
}

async function bundleModule(file, { minify = false } = {}) {
	const path = file instanceof URL ? fileURLToPath(file) : file;
	const result = await build({
		entryPoints: [path],
		bundle: true,
		format: 'esm',
		target: 'es2022',
		platform: 'browser',
		write: false,
		minify,
		sourcemap: minify ? false : 'inline',
		logLevel: 'silent',
	}).catch((error) => {
		const details = (error.errors ?? [])
			.map((e) => `${e.location?.file}:${e.location?.line}: ${e.text}`)
			.join('\n');
		throw new Error(`harness: ${path} does not bundle:\n${details || error.message}`, {
			cause: error,
		});
	});
	return result.outputFiles[0].text;
}

/**
 * Opens a page whose module script is `entry` (bundled by esbuild), in a fresh
 * headless Chromium, and waits until the script sets `window.harnessReady`.
 * Page errors are collected in `errors`; `close()` releases everything.
 * @param {{ entry: string | URL, root?: string, uncapped?: boolean, viewport?: { width: number, height: number }, timeout?: number }} options
 */
export async function openHarness({ entry, root, uncapped = false, viewport, timeout = 60_000 }) {
	const closers = [];
	const close = async () => {
		for (const closeOne of closers.reverse()) await closeOne();
		closers.length = 0;
	};
	try {
		const server = await startServer({ root, scripts: { '/page.js': entry } });
		closers.push(server.close);
		const launched = await launchBrowser({ uncapped });
		closers.push(launched.close);
		const page = await launched.browser.newPage();
		const errors = [];
		page.on('pageerror', (error) => errors.push(String(error?.stack ?? error)));
		page.on('console', (message) => {
			if (message.type() === 'error') errors.push(message.text());
		});
		if (viewport) await page.setViewport(viewport);
		page.setDefaultTimeout(timeout);
		await page.goto(server.url, { waitUntil: 'load' });
		await page.waitForFunction(() => window.harnessReady === true || window.harnessError, {
			timeout,
		});
		const startupError = await page.evaluate(() => window.harnessError);
		if (startupError) throw new Error(`page script failed: ${startupError}`);
		const webgl = await page.evaluate(webglInfo);
		return {
			browser: launched.browser,
			executablePath: launched.executablePath,
			page,
			url: server.url,
			errors,
			webgl,
			/** Runs `fn(window.harness, ...args)` in the page. */
			call: (name, ...args) =>
				page
					.evaluate((n, a) => window.harness[n](...a), name, args)
					.catch((error) => {
						throw new Error(`harness.${name} failed in the page: ${error.message}`, {
							cause: error,
						});
					}),
			close,
		};
	} catch (error) {
		await close();
		throw error;
	}
}

// Runs in the page: which WebGL implementation renders (SwiftShader here).
function webglInfo() {
	const gl = document.createElement('canvas').getContext('webgl2');
	if (!gl) return { webgl2: false };
	const debug = gl.getExtension('WEBGL_debug_renderer_info');
	const range = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE);
	return {
		webgl2: true,
		renderer: gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER),
		vendor: gl.getParameter(debug ? debug.UNMASKED_VENDOR_WEBGL : gl.VENDOR),
		version: gl.getParameter(gl.VERSION),
		pointSizeRange: [range[0], range[1]],
	};
}
