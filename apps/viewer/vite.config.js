import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { sampleFiles } from './sample-files.js';

const here = (path) => fileURLToPath(new URL(path, import.meta.url));

export default defineConfig({
	// Relative URLs, so the built viewer works from any folder of a web server.
	base: './',
	server: { host: '127.0.0.1', port: 5173 },
	preview: { host: '127.0.0.1', port: 4173 },
	build: { target: 'es2022', outDir: 'dist', chunkSizeWarningLimit: 1000 },
	plugins: [
		sampleFiles({
			'/scenes/': here('./scenes'),
			// The real LiDAR sample, converted once for the tests; served, not copied, in git.
			'/scenes/autzen/': here('../../test/fixtures/binary/autzen'),
			// X3DOM's point test pages (MIT), copied for the loader's conformance tests.
			'/scenes/x3dom/': here(
				'../../test/fixtures/conformance/x3dom__x3dom/test/regression-suite/test/cases/points',
			),
		}),
	],
});
