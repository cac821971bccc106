// Bundle size of the full and the points-only import, minified, with three.js
// outside the bundle (what the loader adds to an app that has three.js) and inside.
// Split as an app's bundler splits it: what the import loads up front, and the
// lazy chunks that only scenes needing them load (the point material, Text's
// layout and one chunk per font face).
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
const sizes = (texts) => {
	const code = texts.join('');
	return `${kb(code.length).padStart(10)}  gzip ${kb(gzipSync(code).length).padStart(9)}`;
};
for (const [label, contents] of Object.entries(entries)) {
	for (const withThree of [false, true]) {
		const result = await build({
			stdin: { contents, resolveDir: new URL('.', import.meta.url).pathname, loader: 'js' },
			bundle: true,
			minify: true,
			format: 'esm',
			write: false,
			splitting: true,
			metafile: true,
			outdir: 'out',
			external: withThree ? [] : ['three'],
			logLevel: 'silent',
		});
		const text = new Map(
			result.outputFiles.map((f) => [f.path.replace(/^.*\/out\//, 'out/'), f.text]),
		);
		const outputs = result.metafile.outputs;
		// Up front: the entry and the chunks it imports statically, transitively.
		const initial = new Set();
		const visit = (name) => {
			if (initial.has(name)) return;
			initial.add(name);
			for (const { path, kind } of outputs[name].imports)
				if (kind === 'import-statement' && outputs[path]) visit(path);
		};
		visit(Object.keys(outputs).find((name) => outputs[name].entryPoint === '<stdin>'));
		const lazy = Object.keys(outputs).filter((name) => !initial.has(name) && name.endsWith('.js'));
		console.log(
			`${label.padEnd(68)} ${withThree ? 'with three   ' : 'three outside'}  ${sizes([...initial].map((n) => text.get(n)))}` +
				(lazy.length
					? `   + ${lazy.length} lazy chunks ${sizes(lazy.map((n) => text.get(n)))}`
					: ''),
		);
		if (!withThree)
			for (const name of lazy)
				console.log(
					`    lazy ${(outputs[name].entryPoint ?? name).replace(/^(\.\.\/)+(packages\/)?/, '').padEnd(52)} ${sizes([text.get(name)])}`,
				);
	}
}
