// The HTML of each peer page, written into the run's folder next to the scenes:
// page/ours.page.js for this project and three.js, page/engine.page.js after the
// engine's own script for X3DOM and X_ITE (their pages: test/harness/engines.js).
import { writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { x3domPage, xitePage } from '@pointprops/test/harness/engines';

/** URL path → page script, bundled by the harness's server. */
export const PAGE_SCRIPTS = {
	'/ours.js': new URL('./page/ours.page.js', import.meta.url),
	'/engine.js': new URL('./page/engine.page.js', import.meta.url),
};

// JSON inside <script>: no "</script>" can close it early.
const configScript = (config) =>
	`<script>window.PEER = ${JSON.stringify(config).replace(/</g, '\\u003c')};</script>\n`;

/**
 * @param {string} dir  the served folder
 * @param {typeof import('./engines.js').PEERS} peers
 * @param {{ width: number, height: number, path: object, scenes: { text: string, binary: string },
 *   cloud: { coord: string, color: string, box: object } }} setup
 * @returns {Promise<Map<string, string>>} peer id → page file
 */
export async function writePeerPages(dir, peers, { width, height, path, scenes, cloud }) {
	const pages = new Map();
	for (const peer of peers) {
		const url = scenes[peer.geometry] ?? null;
		const config = { id: peer.id, engine: peer.engine, width, height, path, url, cloud };
		const body = configScript(config);
		let html;
		if (peer.engine === 'x3dom') {
			html = x3domPage({
				width,
				height,
				antialias: peer.antialias,
				scene: `<inline url="${url}" nameSpaceName="peer" mapDEFToID="true"></inline>`,
				body,
				scripts: ['/engine.js'],
			});
		} else if (peer.engine === 'x_ite') {
			html = xitePage({
				width,
				height,
				antialias: peer.antialias,
				src: url,
				body,
				scripts: ['/engine.js'],
			});
		} else {
			html = `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>${peer.name}</title>
<style>html,body{margin:0;background:#000}canvas{display:block}</style></head><body>
${body}<script src="/ours.js"></script></body></html>`;
		}
		const file = `peer-${peer.id}.html`;
		await writeFile(join(dir, file), html);
		pages.set(peer.id, file);
	}
	await writeFile(join(dir, WARM_UP_PAGE), WARM_UP_HTML);
	return pages;
}

/**
 * A page each round opens first: it starts the fresh Chromium's GPU process and
 * SwiftShader with one WebGL frame, so that the round's first engine does not
 * pay for that in its load time.
 */
export const WARM_UP_PAGE = 'peer-warm-up.html';
const WARM_UP_HTML = `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body><script>
const gl = document.body.appendChild(document.createElement('canvas')).getContext('webgl2');
gl.clearColor(0.5, 0.5, 0.5, 1);
gl.clear(gl.COLOR_BUFFER_BIT);
gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
window.harnessReady = true;
</script></body></html>`;
