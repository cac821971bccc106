// X3DLoader in Node: three.js loader conventions, Inline, DEF/USE sharing, warnings.
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LoadingManager } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';

const fixtures = fileURLToPath(new URL('../fixtures/loader/', import.meta.url));
let server;
beforeAll(async () => {
	server = await startServer({ root: fixtures });
});
afterAll(() => server?.close());

/** A LoadingManager that records every URL requested through it. */
function recordingManager() {
	const manager = new LoadingManager();
	manager.requested = [];
	manager.setURLModifier((url) => {
		manager.requested.push(url.replace(server.url, '/'));
		return url;
	});
	return manager;
}

const pointsIn = (object) => {
	const found = [];
	object.traverse((o) => o.isPoints && found.push(o));
	return found;
};

describe('X3DLoader', () => {
	it('loads Inlines relative to the file that references them, once per URL', async () => {
		const manager = recordingManager();
		const result = await new X3DLoader(manager).loadAsync(`${server.url}main.x3d`);
		expect(manager.requested.sort()).toEqual([
			'/does-not-exist.x3d',
			'/leaf.x3d',
			'/main.x3d',
			'/missing.x3d',
			'/sub/part.x3d',
		]);
		// Three Inlines of sub/part.x3d (one after a missing URL): each has the part's points and its nested leaf.
		const points = pointsIn(result.scene);
		expect(points.length).toBe(6);
		expect(points.filter((p) => p.name === 'Pts').length).toBe(3);
		// One GPU geometry for the part, shared by the clones.
		expect(new Set(points.filter((p) => p.name === 'Pts').map((p) => p.geometry)).size).toBe(1);
		expect(result.scene.name).toBe('Inline test');
		const messages = result.warnings.map(String);
		expect(
			messages.some((m) => /main\.x3d:9:5: Inline .*could not load does-not-exist\.x3d/.test(m)),
		).toBe(true);
		expect(result.warnings.every((w) => w.severity === 'warning')).toBe(true);
	});

	it('follows three.js loader conventions: progress, manager.onLoad after every resource', async () => {
		const manager = recordingManager();
		const events = [];
		manager.onStart = () => events.push('start');
		manager.onLoad = () => events.push('managerLoad');
		const loader = new X3DLoader(manager);
		const result = await new Promise((resolve, reject) => {
			loader.load(
				`${server.url}sub/part.x3d`,
				(loaded) => {
					events.push('onLoad');
					resolve(loaded);
				},
				(progress) => events.push(progress.type ?? 'progress'),
				reject,
			);
		});
		await new Promise((r) => setTimeout(r, 0));
		expect(events[0]).toBe('start');
		expect(events.indexOf('onLoad')).toBeLessThan(events.indexOf('managerLoad'));
		expect(events).toContain('progress');
		expect(Object.keys(result).sort()).toEqual(
			[
				'animations',
				'applyEnvironment',
				'attachHeadlight',
				'background',
				'cameras',
				'fog',
				'lights',
				'metadata',
				'navigationInfo',
				'pointClouds',
				'scene',
				'stats',
				'warnings',
			].sort(),
		);
		expect(result.stats).toMatchObject({ shapes: 2, points: 3, drawCalls: 2 });
	});

	it('reports an Inline cycle as an error and keeps the rest', async () => {
		const result = await new X3DLoader().loadAsync(`${server.url}cycle.x3d`);
		expect(result.warnings.filter((w) => w.severity === 'error').map((w) => w.message)).toEqual([
			expect.stringMatching(/^Inline cycle: .*cycle\.x3d → .*cycle\.x3d; left out$/),
		]);
		// The root scene is the first open file: its own Inline of itself is the cycle.
		expect(pointsIn(result.scene).length).toBe(1);
	});

	it('calls onError with a positioned message for malformed XML', async () => {
		const loader = new X3DLoader();
		const text = '<X3D><Scene>\n<Shape>\n</Scene></X3D>';
		await expect(loader.parse(text, '', 'broken.x3d')).rejects.toThrow(
			/^THREE\.X3DLoader: broken\.x3d:3:\d+: malformed XML/,
		);
	});

	it('shares geometry and material between a DEF and its USEs and clones the objects', async () => {
		const text = `<X3D><Scene>
<Transform DEF='T'><Shape DEF='S'><Appearance><Material emissiveColor='1 0 0'/><PointProperties pointSizeScaleFactor='4'/></Appearance>
<PointSet><Coordinate point='0 0 0 1 1 1'/><Color color='1 0 0 0 1 0'/></PointSet></Shape></Transform>
<Transform USE='T' translation='9 9 9'/>
<Shape USE='S'/>
</Scene></X3D>`;
		const result = await new X3DLoader().parse(text, '', 'share.x3d');
		const points = pointsIn(result.scene);
		expect(points.length).toBe(3);
		expect(new Set(points.map((p) => p.geometry)).size).toBe(1);
		expect(new Set(points.map((p) => p.material)).size).toBe(1);
		expect(new Set(points).size).toBe(3);
		const [first, second] = result.scene.children;
		expect(first.name).toBe('T');
		expect(second.name).toBe('T');
		expect(second.userData.x3d.type).toBe('Transform');
		// Attributes on a USE are ignored: the clone keeps the DEF's translation.
		expect(second.position.toArray()).toEqual([0, 0, 0]);
		expect(result.stats.geometries).toBe(1);
	});

	const colorScene = `<X3D><Scene><Shape><Appearance><Material emissiveColor='0.5 0.5 0.5'/></Appearance>
<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>
<Shape><PointSet><Coordinate point='0 0 0 1 0 0'/><Color color='0.5 0 1 0.2 0.2 0.2'/></PointSet></Shape></Scene></X3D>`;

	it('keeps X3D colours as sRGB numbers in the default colour model (as X3D browsers mix them)', async () => {
		const result = await new X3DLoader().parse(colorScene);
		const [plain, colored] = pointsIn(result.scene);
		expect(plain.material.color.r).toBe(0.5);
		expect(plain.material.userData.colorSpace).toBe('srgb');
		// Per-point colours are uploaded as written (no CPU pass over big clouds) and used as they are.
		expect(Array.from(colored.geometry.getAttribute('color').array)).toEqual(
			[0.5, 0, 1, 0.2, 0.2, 0.2].map(Math.fround),
		);
		const shader = {
			vertexShader: '#include <common>\n#include <color_vertex>',
			fragmentShader: '#include <colorspace_fragment>',
			outputColorSpace: 'srgb',
			uniforms: {},
		};
		colored.material.onBeforeCompile(shader);
		expect(shader.vertexShader).not.toMatch(/x3dSRGBToLinear/);
		expect(shader.fragmentShader).not.toMatch(/colorspace_fragment/); // already display sRGB
	});

	it("converts X3D sRGB colours to three.js linear working colours with colorModel 'linear'", async () => {
		const result = await new X3DLoader().setOptions({ colorModel: 'linear' }).parse(colorScene);
		const [plain, colored] = pointsIn(result.scene);
		const linearHalf = Math.pow((0.5 + 0.055) / 1.055, 2.4);
		expect(plain.material.color.r).toBeCloseTo(linearHalf, 6);
		// Per-point colours are uploaded as written (no CPU pass over big clouds) and decoded in the shader.
		expect(Array.from(colored.geometry.getAttribute('color').array)).toEqual(
			[0.5, 0, 1, 0.2, 0.2, 0.2].map(Math.fround),
		);
		expect(colored.material.customProgramCacheKey()).toMatch(/srgb/);
		const shader = {
			vertexShader: '#include <common>\n#include <color_vertex>',
			fragmentShader: '',
		};
		colored.material.onBeforeCompile(shader);
		expect(shader.vertexShader).toMatch(/vColor\.rgb = x3dSRGBToLinear\( vColor\.rgb \)/);
	});

	it('rejects an unknown colour model', () => {
		expect(() => new X3DLoader().setOptions({ colorModel: 'LINEAR' })).toThrow(
			/colorModel must be one of 'x3d', 'linear'/,
		);
	});

	it('keeps CoordinateDouble precise: offset in the object matrix, small float32 positions', async () => {
		const text = `<X3D><Scene><Shape><PointSet><CoordinateDouble point='636001.25 6259243.5 406.125 636003.25 6259245.5 408.125'/></PointSet></Shape></Scene></X3D>`;
		const result = await new X3DLoader().parse(text);
		const [cloud] = pointsIn(result.scene);
		expect(Array.from(cloud.geometry.getAttribute('position').array)).toEqual([
			-1, -1, -1, 1, 1, 1,
		]);
		expect(cloud.position.toArray()).toEqual([636002.25, 6259244.5, 407.125]);
	});

	it('turns warnings into errors with strict: true', async () => {
		const loader = new X3DLoader().setOptions({ strict: true });
		await expect(
			loader.parse(
				`<X3D><Scene><Shape><PointSet><Coordinate point='0 0 0'/><Color color='1 0 0 0 1 0'/></PointSet></Shape></Scene></X3D>`,
				'',
				'strict.x3d',
			),
		).rejects.toThrow(
			/strict\.x3d:1:\d+: PointSet .* field color: 2 colours for 1 points; colours left out/,
		);
	});

	it('reads gzipped X3D', async () => {
		const text = `<X3D><Scene><Shape><PointSet><Coordinate point='1 2 3'/></PointSet></Shape></Scene></X3D>`;
		const result = await new X3DLoader().parse(gzipSync(text).buffer);
		expect(result.stats.points).toBe(1);
	});

	it('names what it ignores: Script, sensors and unknown nodes, whose children are still read', async () => {
		const text = `<X3D><Scene><Script DEF='s'/><TouchSensor/><Frobnicator><Shape><PointSet><Coordinate point='1 2 3'/></PointSet></Shape></Frobnicator></Scene></X3D>`;
		const result = await new X3DLoader().parse(text, '', 'ignored.x3d');
		expect(result.warnings.map((w) => w.message)).toEqual([
			'Script is not executed or drawn by this loader; ignored',
			'TouchSensor is not executed or drawn by this loader; ignored',
			'unknown node Frobnicator; its children are read',
		]);
		expect(result.stats.points).toBe(1);
	});
});

describe('X3DLoader results', () => {
	it('sets the bound Background and Fog on the scene', async () => {
		const text = `<X3D><Scene><Background skyColor='0.5 0.5 1'/><Background skyColor='1 0 0'/><Fog color='1 1 1' visibilityRange='50'/></Scene></X3D>`;
		const result = await new X3DLoader().parse(text);
		expect(result.scene.background).toBe(result.background.color);
		expect(result.background.skyColor).toEqual([0.5, 0.5, 1]);
		expect(result.scene.fog).toBe(result.fog);
		expect(result.fog.far).toBe(50);
	});

	it("lights points with X3D's ambient term once: the point material divides out the mean Material ambientIntensity the AmbientLight carries", async () => {
		const text = `<X3D><Scene><DirectionalLight ambientIntensity='1'/>
<Shape><Appearance><Material ambientIntensity='0.4'/><PointProperties/></Appearance><PointSet><Coordinate point='0 0 0'/></PointSet></Shape>
<Shape><Appearance><Material ambientIntensity='0.2'/></Appearance><IndexedTriangleSet index='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/></IndexedTriangleSet></Shape></Scene></X3D>`;
		const result = await new X3DLoader().setOptions({ pointLighting: 'sphere' }).parse(text);
		const ambient = result.lights.find((light) => light.isAmbientLight);
		const mean = (0.4 + 0.2) / 2;
		expect(ambient.intensity).toBeCloseTo(Math.PI * mean, 12);
		let points;
		result.scene.traverse((o) => o.isPoints && (points = o));
		// The shader computes ambient/π · ambientIntensity: X3D's 1 · 0.4 for this material.
		expect((ambient.intensity / Math.PI) * points.material.ambientIntensity).toBeCloseTo(0.4, 12);
	});
});
