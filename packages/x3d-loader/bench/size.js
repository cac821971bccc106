// Bundle size of the full and the points-only import, minified, with three.js
// outside the bundle (what the loader adds to an app that has three.js) and inside.
//   node packages/x3d-loader/bench/size.js
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';

const entries = {
	"import { X3DLoader } from '@pointprops/x3d-loader'":
		"import { X3DLoader } from '../src/index.js'; console.log(X3DLoader);",
	"import { X3DPointsLoader } from '@pointprops/x3d-loader/points'":
		"import { X3DPointsLoader } from '../src/points.js'; console.log(X3DPointsLoader);",
	"import { parseX3D } from '@pointprops/x3d-loader/core'":
		"import { parseX3D } from '../src/core/index.js'; console.log(parseX3D);",
};

const kb = (n) => `${(n / 1024).toFixed(1)} KiB`;
for (const [label, contents] of Object.entries(entries)) {
	for (const withThree of [false, true]) {
		const result = await build({
			stdin: { contents, resolveDir: new URL('.', import.meta.url).pathname, loader: 'js' },
			bundle: true,
			minify: true,
			format: 'esm',
			write: false,
			splitting: false,
			outdir: 'out',
			external: withThree ? [] : ['three'],
			logLevel: 'silent',
		});
		// Dynamic imports (the point material) become separate chunks only with splitting; count them in.
		const code = result.outputFiles.map((f) => f.text).join('');
		console.log(
			`${label.padEnd(68)} ${withThree ? 'with three ' : 'three outside'}  ${kb(code.length).padStart(10)}  gzip ${kb(gzipSync(code).length).padStart(9)}`,
		);
	}
}
