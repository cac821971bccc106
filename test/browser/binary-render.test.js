// BinaryGeometry in a real browser: quantized points far from the origin land
// at the pixels the test predicts from the camera matrices in float64, with the
// file's sRGB colours; lit triangles with normals under a non-uniform
// dequantisation are shaded as their decoded normals say.
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Matrix4, Vector4 } from 'three';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { packBinaryGeometry } from '../support/binary-writer.js';
import { referenceDecode } from '../support/binary-reference.js';

const SIZE = 64;
// A georeferenced place (State Plane feet, like the Autzen survey): float32 cannot hold it finely.
const CENTER = [636500.25, 849100.5, 450];
const CAMERA = {
	position: [CENTER[0], CENTER[1], CENTER[2] + 100],
	target: CENTER,
	fov: 40,
	near: 1,
	far: 500,
};

let harness;
let root;
beforeAll(async () => {
	root = await mkdtemp(join(tmpdir(), 'binary-render-'));
	harness = await openHarness({ entry: new URL('./pages/binary.page.js', import.meta.url), root });
});
afterAll(async () => {
	await harness?.close();
	if (root) await rm(root, { recursive: true, force: true });
});

async function write(files) {
	for (const [name, data] of Object.entries(files)) await writeFile(join(root, name), data);
}

/** clip = P · V · p in float64; the window pixel (x right, y down) that holds it. */
function pixelOf(p, { projection, view }) {
	const clip = new Vector4(p[0], p[1], p[2], 1)
		.applyMatrix4(new Matrix4().fromArray(view))
		.applyMatrix4(new Matrix4().fromArray(projection));
	const x = ((clip.x / clip.w + 1) / 2) * SIZE;
	const y = ((1 - clip.y / clip.w) / 2) * SIZE;
	return [Math.floor(x), Math.floor(y)];
}

/** The world point seen at the centre of pixel (x, y), `distance` in front of the camera. */
function pointAtPixel(x, y, distance, { projection, view }) {
	const inverse = new Matrix4()
		.fromArray(projection)
		.multiply(new Matrix4().fromArray(view))
		.invert();
	const ndc = [((x + 0.5) / SIZE) * 2 - 1, 1 - ((y + 0.5) / SIZE) * 2];
	const near = new Vector4(ndc[0], ndc[1], -1, 1).applyMatrix4(inverse);
	const far = new Vector4(ndc[0], ndc[1], 1, 1).applyMatrix4(inverse);
	const a = [near.x / near.w, near.y / near.w, near.z / near.w];
	const b = [far.x / far.w, far.y / far.w, far.z / far.w];
	const direction = b.map((v, k) => v - a[k]);
	const length = Math.hypot(...direction);
	return CAMERA.position.map((c, k) => c + (direction[k] / length) * distance);
}

/** sRGB bytes for points on every `spacing`-th pixel, at varied distances. */
function cloudOnGrid(matrices, spacing) {
	const targets = [];
	const points = [];
	const colors = [];
	let i = 0;
	for (let y = 3; y < SIZE - 3; y += spacing)
		for (let x = 3; x < SIZE - 3; x += spacing) {
			targets.push([x, y]);
			points.push(...pointAtPixel(x, y, 90 + ((i * 7) % 20), matrices));
			colors.push(((i * 53) % 200) + 55, ((i * 97) % 200) + 55, ((i * 31) % 200) + 55);
			i++;
		}
	return {
		targets,
		points: Float64Array.from(points),
		colors: colors.map((c) => c / 255),
		bytes: colors,
	};
}

describe('BinaryGeometry rendering', () => {
	it('puts Int16 points at their predicted pixels with their sRGB colours', async () => {
		const matrices = await harness.call('cameraMatrices', {
			camera: CAMERA,
			width: SIZE,
			height: SIZE,
		});
		const cloud = cloudOnGrid(matrices, 4);
		const packed = packBinaryGeometry({ name: 'grid', points: cloud.points, colors: cloud.colors });
		await write({ ...packed.files, 'grid.x3d': scene(`<Shape>${packed.element}</Shape>`) });
		const out = await harness.call('render', {
			url: `${harness.url}grid.x3d`,
			camera: CAMERA,
			width: SIZE,
			height: SIZE,
		});
		expect(out.warnings).toEqual([]);
		expect(out.glErrors).toBe(0);
		expect(out.stats.gpuBytes).toBe(cloud.targets.length * 9);
		expect(out.materials).toEqual(['PointsMaterial']);
		// After the upload the CPU copies are gone.
		expect(out.drawn).toEqual([{ released: true, normalized: true }]);
		const image = new Pixels(out.pixels);
		const reference = referenceDecode(packed.attributes, packed.files, cloud.targets.length);
		cloud.targets.forEach((target, i) => {
			const predicted = pixelOf(reference.positions.subarray(i * 3, i * 3 + 3), matrices);
			expect(predicted).toEqual(target);
			const [r, g, b] = image.at(...predicted);
			const want = cloud.bytes.slice(i * 3, i * 3 + 3);
			expect(
				Math.max(Math.abs(r - want[0]), Math.abs(g - want[1]), Math.abs(b - want[2])),
			).toBeLessThanOrEqual(2);
		});
		// One pixel per point, nothing elsewhere.
		expect(image.count(([r, g, b]) => r + g + b > 30)).toBe(cloud.targets.length);
		expect(harness.errors).toEqual([]);
	});

	it('draws them with PointProperties, decoding the sRGB colours in its shader', async () => {
		const matrices = await harness.call('cameraMatrices', {
			camera: CAMERA,
			width: SIZE,
			height: SIZE,
		});
		const cloud = cloudOnGrid(matrices, 6);
		const packed = packBinaryGeometry({
			name: 'pp',
			points: cloud.points,
			colors: cloud.colors,
			coordType: 'Uint16',
			layout: 'strided',
		});
		const appearance =
			"<Appearance><PointProperties pointSizeScaleFactor='3' pointSizeMinValue='3' pointSizeMaxValue='3'/></Appearance>";
		await write({
			...packed.files,
			'pp.x3d': scene(`<Shape>${appearance}${packed.element}</Shape>`),
		});
		const out = await harness.call('render', {
			url: `${harness.url}pp.x3d`,
			camera: CAMERA,
			width: SIZE,
			height: SIZE,
		});
		expect(out.warnings).toEqual([]);
		expect(out.materials).toEqual(['PointPropertiesMaterial']);
		const image = new Pixels(out.pixels);
		const reference = referenceDecode(packed.attributes, packed.files, cloud.targets.length);
		cloud.targets.forEach((target, i) => {
			const [x, y] = pixelOf(reference.positions.subarray(i * 3, i * 3 + 3), matrices);
			expect([x, y]).toEqual(target);
			const want = cloud.bytes.slice(i * 3, i * 3 + 3);
			// A 3 px splat: its centre and its corners.
			for (const [dx, dy] of [
				[0, 0],
				[-1, -1],
				[1, 1],
			]) {
				const [r, g, b] = image.at(x + dx, y + dy);
				expect(
					Math.max(Math.abs(r - want[0]), Math.abs(g - want[1]), Math.abs(b - want[2])),
				).toBeLessThanOrEqual(2);
			}
		});
	});

	it('lights triangles by their decoded normals under a non-uniform dequantisation', async () => {
		// A square facing the camera, its size very unequal per axis, with normals tilted to n.
		const n = [1, 2, 3].map((v) => v / Math.hypot(1, 2, 3));
		const half = [20, 12, 0.5];
		const corners = [
			[-1, -1, -1],
			[1, -1, 1],
			[-1, 1, -1],
			[1, 1, 1],
		];
		const points = Float64Array.from(
			corners.flatMap((c) => c.map((v, k) => CENTER[k] + v * half[k])),
		);
		const normals = Float64Array.from(corners.flatMap(() => n));
		const packed = packBinaryGeometry({
			name: 'lit',
			points,
			normals,
			normalType: 'Int16',
			vertexCount: [4],
			primType: ['TRIANGLESTRIP'],
		});
		const element = packed.element.replace('/>', " solid='false'/>");
		await write({
			...packed.files,
			'lit.x3d': scene(
				`<Shape><Appearance><Material diffuseColor='1 1 1'/></Appearance>${element}</Shape>`,
			),
		});
		const out = await harness.call('render', {
			url: `${harness.url}lit.x3d`,
			camera: CAMERA,
			width: SIZE,
			height: SIZE,
			light: true,
		});
		expect(out.warnings).toEqual([]);
		expect(out.materials).toEqual(['MeshPhongMaterial']);
		// X3D: diffuse · max(N·L, 0) with L = +z, lit in sRGB (the default colour model), shown as it is.
		const srgb = Math.round(255 * Math.max(0, n[2]));
		const [r, g, b] = new Pixels(out.pixels).at(SIZE / 2, SIZE / 2);
		expect(Math.abs(r - srgb)).toBeLessThanOrEqual(2);
		expect([g, b]).toEqual([r, r]);
	});
});

function scene(shapes) {
	return `<X3D profile='Immersive' version='3.3'><Scene><NavigationInfo headlight='false'/>${shapes}</Scene></X3D>`;
}
