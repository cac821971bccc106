// The X3D browsers this project is measured against, X3DOM 1.8 and X_ITE, served
// from their npm packages as plain pages: one place that knows how each one is put
// on a page and how its antialiasing is turned off. Used by the loader's text bench
// and by the bench's peers block (apps/bench/src/peers/).
import { readFileSync } from 'node:fs';
import { symlink } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const require = createRequire(import.meta.url);
const X3DOM_DIR = dirname(require.resolve('x3dom/package.json'));
// x_ite exports no package.json: its dist folder is where its main file is.
const X_ITE_DIST = dirname(require.resolve('x_ite'));
const versionOf = (file) => JSON.parse(readFileSync(file, 'utf8')).version;

export const ENGINE_VERSIONS = Object.freeze({
	x3dom: versionOf(join(X3DOM_DIR, 'package.json')),
	x_ite: versionOf(join(X_ITE_DIST, '..', 'package.json')),
});

/** Links the engines' files into a served folder as /x3dom/ and /x_ite/. */
export async function linkEngines(dir) {
	await symlink(X3DOM_DIR, join(dir, 'x3dom'));
	await symlink(X_ITE_DIST, join(dir, 'x_ite'));
}

// X3DOM 1.8.3 asks for `antialias: !SSAO` (gfx_webgl.js, setupContext): there is no
// option to turn it off without turning SSAO on, so the page asks the canvas itself.
const NO_CONTEXT_ANTIALIAS = `<script>
{
	const getContext = HTMLCanvasElement.prototype.getContext;
	HTMLCanvasElement.prototype.getContext = function (type, attributes) {
		return getContext.call(this, type, attributes && { ...attributes, antialias: false });
	};
}
</script>`;

const head = (title, scripts) =>
	`<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>${title}</title>
<style>html,body{margin:0;background:#000}</style>${scripts}</head>`;

const scriptTags = (scripts) => scripts.map((src) => `<script src="${src}"></script>`).join('\n');

/**
 * An X3DOM page: an <x3d> element of width × height CSS px whose scene holds
 * `scene` (X3DOM's HTML, e.g. an <inline>), then `scripts` (classic, in order).
 * @param {{ width: number, height: number, scene?: string, scripts?: string[],
 *   body?: string, antialias?: boolean }} options  antialias false: the WebGL context without MSAA
 */
export function x3domPage({
	width,
	height,
	scene = '',
	scripts = [],
	body = '',
	antialias = true,
}) {
	return `${head(`X3DOM ${ENGINE_VERSIONS.x3dom}`, `${antialias ? '' : NO_CONTEXT_ANTIALIAS}\n<script src="/x3dom/x3dom.js"></script>`)}<body>
<x3d id="x3d" width="${width}px" height="${height}px" showStat="false" showLog="false"><scene id="scene">${scene}</scene></x3d>
${body}${scriptTags(scripts)}</body></html>`;
}

/**
 * An X_ITE page: an <x3d-canvas> of width × height CSS px loading `src` (or nothing),
 * then `scripts`. antialias false sets the browser option Antialiased (X_ITE's
 * multisampled framebuffer, 4 samples by default, becomes a plain one).
 * @param {{ width: number, height: number, src?: string | null, scripts?: string[],
 *   body?: string, antialias?: boolean }} options
 */
export function xitePage({ width, height, src = null, scripts = [], body = '', antialias = true }) {
	const attributes = [
		'id="x3d"',
		src ? `src="${src}"` : '',
		'splashScreen="false"',
		antialias ? '' : 'antialiased="false"',
		`style="width:${width}px;height:${height}px"`,
	].filter(Boolean);
	return `${head(`X_ITE ${ENGINE_VERSIONS.x_ite}`, '\n<script src="/x_ite/x_ite.min.js"></script>')}<body>
<x3d-canvas ${attributes.join(' ')}></x3d-canvas>
${body}${scriptTags(scripts)}</body></html>`;
}
