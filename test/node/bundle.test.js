// "Leave out what the scene does not need": an app that imports only the points
// entry does not bundle the mesh, line, animation or environment handlers, and the
// point material is a lazy chunk that only scenes with PointProperties load.
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { describe, expect, it } from 'vitest';

const loaderSource = fileURLToPath(new URL('../../packages/x3d-loader/src/', import.meta.url));

async function bundledModules(contents) {
	const result = await build({
		stdin: { contents, resolveDir: loaderSource, loader: 'js' },
		bundle: true,
		minify: true,
		format: 'esm',
		splitting: true,
		outdir: 'out',
		write: false,
		metafile: true,
		external: ['three'],
		logLevel: 'silent',
	});
	const outputs = Object.values(result.metafile.outputs);
	const modulesOf = (output) =>
		Object.entries(output.inputs)
			.filter(([, input]) => input.bytesInOutput > 0)
			.map(([path]) => path.replace(/^.*?packages\//, 'packages/'));
	const entry = outputs.find((output) => output.entryPoint);
	return {
		entry: modulesOf(entry),
		lazy: outputs.filter((output) => output !== entry).flatMap(modulesOf),
	};
}

describe('bundles', () => {
	it('the points entry leaves out mesh, line, animation and environment handlers', async () => {
		const { entry, lazy } = await bundledModules(
			"import { X3DPointsLoader } from './points.js'; console.log(X3DPointsLoader);",
		);
		const left = [...entry, ...lazy].filter((path) =>
			/handlers\/(Geometry3D|Time|Interpolation|EnvironmentalEffects)\/|handlers\/Rendering\/(?!PointSet|properties)|three\/animation\/|geometry\/(polygons|normals|mesh|indexed|primitives)/.test(
				path,
			),
		);
		expect(left).toEqual([]);
		expect(entry.some((path) => path.endsWith('handlers/Rendering/PointSet.js'))).toBe(true);
		expect(entry.some((path) => path.endsWith('handlers/X3DOM/BinaryGeometry.js'))).toBe(true);
	});

	it('loads the streaming point cloud code lazily, only for scenes with x3d-pack octrees', async () => {
		const { entry, lazy } = await bundledModules(
			"import { X3DPointsLoader } from './points.js'; console.log(X3DPointsLoader);",
		);
		const streaming = (path) => /octree\/(StreamingPointCloud|select|build)\.js$/.test(path);
		expect(entry.filter(streaming)).toEqual([]);
		expect(lazy.filter(streaming)).toHaveLength(3);
	});

	it('loads the point material lazily, as its own chunk', async () => {
		const { entry, lazy } = await bundledModules(
			"import { X3DLoader } from './index.js'; console.log(X3DLoader);",
		);
		const material = (path) => path.includes('pointprops-material/src/');
		expect(entry.filter(material)).toEqual([]);
		expect(lazy.some(material)).toBe(true);
	});
});
