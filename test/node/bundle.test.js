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
	// Lazy chunks are entry points too (of their dynamic imports): the entry is stdin's.
	const entry = outputs.find((output) => output.entryPoint === '<stdin>');
	const chunks = outputs.filter((output) => output !== entry).map(modulesOf);
	return { entry: modulesOf(entry), lazy: chunks.flat(), chunks };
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

	it('the points entry has no Text handler, text layout or font', async () => {
		const { entry, lazy } = await bundledModules(
			"import { X3DPointsLoader } from './points.js'; console.log(X3DPointsLoader);",
		);
		expect(
			[...entry, ...lazy].filter((path) =>
				/handlers\/Text\/|three\/text\/|nodes\/Text\//.test(path),
			),
		).toEqual([]);
	});

	it('loads the Text layout and each font face lazily, one chunk per face', async () => {
		const { entry, lazy, chunks } = await bundledModules(
			"import { X3DLoader } from './index.js'; console.log(X3DLoader);",
		);
		// The entry has the Text handler (a few lines), not its layout, geometry or fonts.
		expect(entry.some((path) => path.endsWith('handlers/Text/Text.js'))).toBe(true);
		expect(entry.filter((path) => path.includes('three/text/'))).toEqual([]);
		expect(lazy).toContain('packages/x3d-loader/src/three/text/build.js');
		expect(lazy).toContain('packages/x3d-loader/src/three/text/layout.js');
		const faces = chunks.map((modules) =>
			modules.filter((path) => path.includes('three/text/fonts/')),
		);
		expect(faces.filter((f) => f.length > 1)).toEqual([]); // never two faces in one chunk
		expect(faces.flat().sort()).toEqual(
			[
				'sans-bold',
				'sans-plain',
				'serif-bold',
				'serif-bolditalic',
				'serif-italic',
				'serif-plain',
				'typewriter-bold',
				'typewriter-plain',
			].map((face) => `packages/x3d-loader/src/three/text/fonts/${face}.js`),
		);
	});

	it('loads the point material lazily, as its own chunk', async () => {
		const { entry, lazy } = await bundledModules(
			"import { X3DLoader } from './index.js'; console.log(X3DLoader);",
		);
		const material = (path) => path.includes('pointprops-material/src/');
		// Only the sRGB transfer functions (the project's one copy in each language) are shared eagerly.
		const shared = [
			'packages/pointprops-material/src/reference.js',
			'packages/pointprops-material/src/shaders/srgb.glsl.js',
		];
		expect(entry.filter(material).filter((path) => !shared.includes(path))).toEqual([]);
		expect(lazy.some((path) => path.endsWith('PointPropertiesMaterial.js'))).toBe(true);
		expect(lazy.some((path) => path.endsWith('pointprops.vert.glsl.js'))).toBe(true);
	});
});
