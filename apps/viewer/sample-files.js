// A Vite plugin that serves sample directories at URL paths (dev and preview)
// and copies them into the build, so the viewer's samples live once in git:
// the LiDAR fixtures stay in test/fixtures, the viewer's own scenes here.
import { existsSync } from 'node:fs';
import { readdir, readFile, stat } from 'node:fs/promises';
import { extname, join, relative, resolve, sep } from 'node:path';

const CONTENT_TYPES = {
	'.x3d': 'model/x3d+xml',
	'.x3dv': 'model/x3d+vrml',
	'.html': 'text/html; charset=utf-8',
	'.xhtml': 'application/xhtml+xml',
	'.png': 'image/png',
	'.jpg': 'image/jpeg',
	'.jpeg': 'image/jpeg',
	'.gif': 'image/gif',
	'.json': 'application/json',
	'.txt': 'text/plain; charset=utf-8',
	'.md': 'text/markdown; charset=utf-8',
};

/**
 * @param {Record<string, string>} mounts  URL path ('/scenes/autzen/') → directory;
 *   the longest matching path wins, so mounts may nest.
 * @returns {import('vite').Plugin}
 */
export function sampleFiles(mounts) {
	const entries = Object.entries(mounts)
		.map(([urlPath, dir]) => [urlPath.replace(/^\/*/, '/').replace(/\/*$/, '/'), resolve(dir)])
		.sort((a, b) => b[0].length - a[0].length);

	/** The file a URL path names, or null when no mount holds it. */
	const fileOf = (urlPath) => {
		for (const [prefix, dir] of entries) {
			if (!urlPath.startsWith(prefix)) continue;
			const file = resolve(dir, '.' + urlPath.slice(prefix.length - 1));
			if (file.startsWith(dir + sep)) return file;
		}
		return null;
	};

	const middleware = async (request, response, next) => {
		try {
			const pathname = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
			const file = fileOf(pathname);
			if (!file) return next();
			const info = await stat(file).catch(() => null);
			if (!info?.isFile()) {
				// A 404, not Vite's fallback to index.html, which would reach the loader as a scene.
				response.statusCode = 404;
				return response.end(`not found: ${pathname}`);
			}
			const body = await readFile(file);
			response.setHeader(
				'content-type',
				CONTENT_TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
			);
			response.setHeader('content-length', body.length);
			response.end(body);
		} catch (error) {
			next(error);
		}
	};

	return {
		name: 'pointprops-sample-files',
		configureServer(server) {
			server.middlewares.use(middleware);
		},
		configurePreviewServer(server) {
			server.middlewares.use(middleware);
		},
		async generateBundle() {
			for (const [prefix, dir] of entries) {
				if (!existsSync(dir)) {
					this.warn(`${relative(process.cwd(), dir)} is missing: ${prefix} left out of the build`);
					continue;
				}
				for (const file of await listFiles(dir)) {
					const fileName = (prefix + relative(dir, file).split(sep).join('/')).slice(1);
					// Where mounts nest, the file goes out only from the mount that serves it.
					if (fileOf('/' + fileName) !== file) continue;
					this.emitFile({ type: 'asset', fileName, source: await readFile(file) });
				}
			}
		},
	};
}

async function listFiles(dir) {
	const files = [];
	for (const entry of await readdir(dir, { withFileTypes: true })) {
		const path = join(dir, entry.name);
		if (entry.isDirectory()) files.push(...(await listFiles(path)));
		else if (entry.isFile()) files.push(path);
	}
	return files;
}
