// BinaryGeometry in whole scenes: a real survey (Autzen, converted by
// tools/ply-to-binarygeometry.js), X3DOM's own scenes whose .bin files are
// missing, X3DOM-style HTML, bounds, fetching and releasing the CPU copies.
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Box3, LoadingManager, Sphere, Vector3 } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';
import { packBinaryGeometry } from '../support/binary-writer.js';
import { decodedPositions, drawables, openSite, sceneWith } from '../support/binary-serve.js';

const fixtures = fileURLToPath(new URL('../fixtures/binary/', import.meta.url));
let server;
let site;
beforeAll(async () => {
	server = await startServer({ root: fixtures });
	site = await openSite();
});
afterAll(async () => {
	await server?.close();
	await site?.close();
});

// The survey's extents and three of its points, read from the source PLY in float64 (see the fixture's README).
const AUTZEN = {
	min: [636001.76, 848935.2, 406.26],
	max: [637179.22, 849497.9, 520.51],
	points: {
		0: [637177.98, 849393.95, 411.19, 84, 102, 93],
		54321: [636569.95, 848963.29, 426.48, 182, 178, 159],
		109999: [636037.88, 849336.94, 423.2, 64, 74, 70],
	},
};
const autzenStep = AUTZEN.min.map((m, k) => (AUTZEN.max[k] - m) / 32767);

describe('Autzen survey as BinaryGeometry', () => {
	for (const binaryBounds of ['declared', 'data']) {
		it(`loads 110,000 points with the survey's box (bounds ${binaryBounds})`, async () => {
			const loader = new X3DLoader().setOptions({ binaryBounds });
			const result = await loader.loadAsync(`${server.url}autzen/autzen.x3d`);
			expect(result.warnings.map(String)).toEqual([]);
			expect(result.stats.points).toBe(110000);
			expect(result.stats.gpuBytes).toBe(110000 * 9);
			const [points] = drawables(result.scene);
			result.scene.updateMatrixWorld(true);
			const box = new Box3().setFromObject(points);
			for (let k = 0; k < 3; k++) {
				// Declared bounds are grown by one step, data bounds lie within half a step.
				expect(Math.abs(box.min.getComponent(k) - AUTZEN.min[k])).toBeLessThanOrEqual(
					autzenStep[k] * 1.000001,
				);
				expect(Math.abs(box.max.getComponent(k) - AUTZEN.max[k])).toBeLessThanOrEqual(
					autzenStep[k] * 1.000001,
				);
			}
			// The README's rounded figures: x 636,001–637,179, y 848,935–849,498, z 406–521 feet.
			expect(box.min.x).toBeGreaterThan(636001);
			expect(box.max.x).toBeLessThan(637180);
			expect(box.max.y).toBeLessThan(849498);
			expect(box.max.z).toBeLessThan(521);
			// Every decoded point inside the box and the sphere three.js culls with.
			const decoded = decodedPositions(points);
			const sphere = new Sphere()
				.copy(points.geometry.boundingSphere)
				.applyMatrix4(points.matrixWorld);
			const p = new Vector3();
			let outside = 0;
			for (let i = 0; i < 110000; i++) {
				p.fromArray(decoded, i * 3);
				if (!box.containsPoint(p) || p.distanceTo(sphere.center) > sphere.radius * (1 + 1e-12))
					outside++;
			}
			expect(outside).toBe(0);
		});
	}

	it('decodes the survey points within half a quantisation step, colours exactly', async () => {
		const result = await new X3DLoader().loadAsync(`${server.url}autzen/autzen.x3d`);
		const [points] = drawables(result.scene);
		const decoded = decodedPositions(points);
		const color = points.geometry.attributes.color;
		expect(color.array).toBeInstanceOf(Uint8Array);
		for (const [i, [x, y, z, r, g, b]] of Object.entries(AUTZEN.points)) {
			[x, y, z].forEach((v, k) =>
				expect(Math.abs(decoded[i * 3 + k] - v)).toBeLessThanOrEqual(autzenStep[k] / 2 + 1e-6),
			);
			expect([0, 1, 2].map((k) => color.array[i * 3 + k])).toEqual([r, g, b]);
		}
	});
});

describe("X3DOM's BinaryGeometry scenes (their .bin files are missing)", () => {
	const cases = [
		[
			'PT_sacp.x3d',
			[
				'A_sacp/BG_0_indexBinary.bin',
				'A_sacp/BG_0_coordNormalBinary.bin+8',
				'A_sacp/BG_0_colorBinary.bin+4',
			],
		],
		[
			'binGeo.x3d',
			[
				'binGeo/BG_0_coordBinary.bin',
				'binGeo/BG_0_normalBinary.bin',
				'binGeo/BG_0_colorBinary.bin',
			],
		],
		[
			'binGeoi.x3d',
			[
				'binGeoi/BG_0_indexBinary.bin',
				'binGeoi/BG_0_coordBinary.bin',
				'binGeoi/BG_0_normalBinary.bin',
				'binGeoi/BG_0_colorBinary.bin',
			],
		],
	];
	it.each(cases)('%s: one warning per missing file, the rest loads', async (file, missing) => {
		const manager = new LoadingManager();
		const requested = [];
		manager.setURLModifier((url) => {
			requested.push(url.replace(`${server.url}x3dom/`, ''));
			return url;
		});
		const result = await new X3DLoader(manager).loadAsync(`${server.url}x3dom/${file}`);
		const binaryWarnings = result.warnings.filter((w) => w.node === 'BinaryGeometry "BG_0"');
		expect(binaryWarnings.length).toBe(missing.length);
		expect(result.warnings.length).toBe(missing.length);
		for (const name of missing) {
			expect(
				binaryWarnings.filter((w) => w.message.includes(`could not load ${name}:`)).length,
			).toBe(1);
			// Fetched as written: `+8` is part of the file name.
			expect(requested).toContain(name);
		}
		expect(drawables(result.scene)).toEqual([]);
		if (file === 'PT_sacp.x3d') expect(result.cameras.length).toBe(1);
	});
});

describe('BinaryGeometry loading', () => {
	const points = Float64Array.from({ length: 30 }, (_, i) => (i * 7.3) % 13);

	it('reads X3DOM-style HTML (lower-case names, a page around the scene)', async () => {
		const packed = packBinaryGeometry({
			name: 'html',
			points,
			colors: new Float64Array(30).fill(0.25),
		});
		const element = packed.element
			.replace('<BinaryGeometry', '<binaryGeometry')
			.replace('vertexCount', 'vertexcount')
			.replace('primType', 'primtype')
			.replace('coordType', 'coordtype')
			.replace('/>', '></binaryGeometry>');
		await site.write({
			...packed.files,
			'page.html': `<!doctype html><html><body><h1>Cloud</h1><x3d width='400px'><scene><shape>${element}</shape></scene></x3d></body></html>`,
		});
		const result = await new X3DLoader().loadAsync(`${site.url}page.html`);
		expect(result.warnings.map(String)).toEqual([]);
		expect(result.stats.points).toBe(10);
	});

	it('fetches each file once, in parallel, through the LoadingManager with progress', async () => {
		const packed = packBinaryGeometry({
			name: 'inter',
			points,
			colors: new Float64Array(30).fill(0.5),
			layout: 'interleaved',
		});
		const other = packBinaryGeometry({
			name: 'sep',
			points,
			colors: new Float64Array(30).fill(0.5),
		});
		await site.write({
			...packed.files,
			...other.files,
			'fetch.x3d': sceneWith(packed.element, other.element),
		});
		const manager = new LoadingManager();
		const requested = [];
		const progress = [];
		let inFlight = 0;
		let maxInFlight = 0;
		manager.setURLModifier((url) => {
			requested.push(url.replace(site.url, ''));
			return url;
		});
		manager.onProgress = (url, loaded, total) =>
			progress.push([url.replace(site.url, ''), loaded, total]);
		manager.itemStart = ((start) => (url) => {
			maxInFlight = Math.max(maxInFlight, ++inFlight);
			start(url);
		})(manager.itemStart);
		manager.itemEnd = ((end) => (url) => {
			inFlight--;
			end(url);
		})(manager.itemEnd);
		const result = await new X3DLoader(manager).loadAsync(`${site.url}fetch.x3d`);
		expect(result.stats.points).toBe(20);
		expect(requested.sort()).toEqual([
			'fetch.x3d',
			'inter_interleaved.bin',
			'sep_color.bin',
			'sep_coord.bin',
		]);
		expect(progress.map(([url]) => url)).toEqual(
			expect.arrayContaining(['inter_interleaved.bin', 'sep_coord.bin', 'sep_color.bin']),
		);
		// The scene and its three buffers were in flight together.
		expect(maxInFlight).toBeGreaterThanOrEqual(4);
	});

	it('shares one GPU geometry between DEF and USE', async () => {
		const packed = packBinaryGeometry({ name: 'use', points });
		const def = packed.element.replace('<BinaryGeometry', "<BinaryGeometry DEF='G'");
		await site.write({ ...packed.files, 'use.x3d': sceneWith(def, "<BinaryGeometry USE='G'/>") });
		const result = await new X3DLoader().loadAsync(`${site.url}use.x3d`);
		const objects = drawables(result.scene);
		expect(objects.length).toBe(2);
		expect(objects[0].geometry).toBe(objects[1].geometry);
		expect(result.stats.gpuBytes).toBe(60);
	});

	it('releases the CPU arrays after upload, unless keepBinaryData', async () => {
		const packed = packBinaryGeometry({
			name: 'rel',
			points,
			colors: new Float64Array(30).fill(0.5),
			layout: 'strided',
		});
		await site.write({ ...packed.files, 'rel.x3d': sceneWith(packed.element) });
		for (const keepBinaryData of [false, true]) {
			const result = await new X3DLoader()
				.setOptions({ keepBinaryData })
				.loadAsync(`${site.url}rel.x3d`);
			const [object] = drawables(result.scene);
			const owners = Object.values(object.geometry.attributes).map((a) => a.data ?? a);
			// What WebGLAttributes does after gl.bufferData.
			for (const owner of owners) owner.onUploadCallback();
			for (const owner of owners) expect(owner.array === null).toBe(!keepBinaryData);
		}
	});

	it('bounds from the data when asked: the box of the decoded points', async () => {
		// size twice the data's extent: the declared box is X3DOM's (position ± size/2), the data's is half.
		const packed = packBinaryGeometry({
			name: 'bounds',
			points,
			position: [6, 6, 6],
			size: [26, 26, 26],
		});
		await site.write({ ...packed.files, 'bounds.x3d': sceneWith(packed.element) });
		for (const binaryBounds of ['declared', 'data']) {
			const result = await new X3DLoader()
				.setOptions({ binaryBounds })
				.loadAsync(`${site.url}bounds.x3d`);
			const [object] = drawables(result.scene);
			const box = object.geometry.boundingBox.clone().applyMatrix4(object.matrix);
			const decoded = decodedPositions(object);
			const expected = new Box3().setFromArray(decoded);
			if (binaryBounds === 'data') {
				expect(box.min.distanceTo(expected.min)).toBeLessThan(1e-9);
				expect(box.max.distanceTo(expected.max)).toBeLessThan(1e-9);
			} else {
				// position ± size/2, grown by one step (size / 32767).
				for (let k = 0; k < 3; k++) {
					expect(box.min.getComponent(k)).toBeCloseTo(-7 - 26 / 32767, 9);
					expect(box.max.getComponent(k)).toBeCloseTo(19 + 26 / 32767, 9);
				}
			}
		}
	});
});
