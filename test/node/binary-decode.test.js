// BinaryGeometry: every attribute type and layout decodes to what docs/design.md §2
// says, compared with an independent float64 decode of the same bytes; the
// integers stay on the GPU as they are in the file.
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Matrix4 } from 'three';
import { X3DLoader, computeStats } from '@pointprops/x3d-loader';
import { isFloat, packBinaryGeometry, TYPES } from '../support/binary-writer.js';
import { referenceDecode } from '../support/binary-reference.js';
import {
	decodedNormals,
	decodedPositions,
	drawables,
	inflated,
	maxDifference,
	openSite,
	sceneWith,
} from '../support/binary-serve.js';

let site;
beforeAll(async () => {
	site = await openSite();
});
afterAll(() => site?.close());

/** Deterministic points in a box with unequal sides, far from the origin, corners included. */
function cloud(count, seed = 1) {
	let s = seed;
	const random = () => (s = (s * 1103515245 + 12345) % 2147483648) / 2147483648;
	const min = [1000, -5, 0.5];
	const extent = [10, 8, 0.25];
	const points = new Float64Array(count * 3);
	for (let i = 0; i < count; i++)
		for (let k = 0; k < 3; k++) points[i * 3 + k] = min[k] + extent[k] * (i < 2 ? i : random());
	const colors = Float64Array.from({ length: count * 4 }, random);
	const normals = new Float64Array(count * 3);
	for (let i = 0; i < count; i++) {
		const v = [random() - 0.5, random() - 0.5, random() - 0.5];
		const length = Math.hypot(...v) || 1;
		normals.set(
			v.map((c) => c / length),
			i * 3,
		);
	}
	const texCoords = Float64Array.from({ length: count * 2 }, random);
	return { points, colors, normals, texCoords, count };
}

let sceneNumber = 0;
/** Writes the packed geometry and a scene around it; loads it. */
async function load(packed, { options, shape } = {}) {
	const name = `scene${++sceneNumber}.x3d`;
	await site.write({
		...packed.files,
		[name]: sceneWith(shape ? shape(packed.element) : packed.element),
	});
	const loader = new X3DLoader();
	if (options) loader.setOptions(options);
	return loader.loadAsync(site.url + name);
}

/** Half the quantisation step per axis; for floats, float32 rounding of values near 1010. */
const stepOf = (packed, type) =>
	isFloat(type)
		? [1, 1, 1].map(() => (type === 'Float32' ? 1010 * 2 ** -24 : 0))
		: packed.size.map((s) => s / TYPES[type][1] / 2);

describe('BinaryGeometry types and layouts', () => {
	const data = cloud(40);
	const cases = [];
	for (const coordType of Object.keys(TYPES))
		for (const layout of ['separate', 'strided', 'interleaved']) cases.push({ coordType, layout });

	it.each(cases)('$coordType coords, $layout', async ({ coordType, layout }) => {
		const packed = packBinaryGeometry({
			name: `t_${coordType}_${layout}`,
			points: data.points,
			coordType,
			layout,
			colors: data.colors,
			colorType: 'Uint8',
		});
		const result = await load(packed);
		expect(result.warnings.map(String)).toEqual([]);
		const [points] = drawables(result.scene);
		expect(points.isPoints).toBe(true);
		const reference = referenceDecode(packed.attributes, packed.files, data.count);

		// Decoded positions: the independent decode within float rounding, the original points within half a step.
		const decoded = decodedPositions(points);
		const uploadsAsIs = /^(Int|Uint)(8|16)$|^Float32$/.test(coordType);
		const rounding = uploadsAsIs ? 1e-9 : 2 ** -22 * 1010;
		expect(maxDifference(decoded, reference.positions)).toBeLessThan(rounding);
		const step = stepOf(packed, coordType);
		for (let k = 0; k < 3; k++)
			expect(maxDifference(decoded, data.points, 3, k)).toBeLessThanOrEqual(step[k] + rounding);

		const position = points.geometry.attributes.position;
		if (uploadsAsIs) {
			// Zero-copy: the file's integers, normalized; the dequantisation is the matrix.
			const array = position.isInterleavedBufferAttribute ? position.data.array : position.array;
			expect(array).toBeInstanceOf(TYPES[coordType][0]);
			expect(position.normalized).toBe(!isFloat(coordType));
			if (!isFloat(coordType)) {
				const [cx, cy, cz] = reference.center;
				const [sx, sy, sz] = reference.size;
				const expected = new Matrix4()
					.makeTranslation(cx, cy, cz)
					.multiply(new Matrix4().makeScale(sx, sy, sz));
				expect(points.matrix.elements).toEqual(expected.elements);
			} else expect(points.matrix.equals(new Matrix4())).toBe(true);
			// GPU bytes are the file's bytes.
			const fileBytes = Object.values(packed.files).reduce((sum, f) => sum + f.byteLength, 0);
			expect(result.stats.gpuBytes).toBe(fileBytes);
		}
		if (layout === 'interleaved') {
			// One buffer for every attribute of the interleaved file.
			expect(Boolean(position.isInterleavedBufferAttribute)).toBe(uploadsAsIs);
			if (uploadsAsIs) expect(points.geometry.attributes.color.data).toBe(position.data);
		}

		const color = points.geometry.attributes.color;
		const colors = Float64Array.from({ length: data.count * 3 }, (_, i) =>
			color.getComponent(Math.floor(i / 3), i % 3),
		);
		expect(maxDifference(colors, reference.colors)).toBeLessThan(1e-6);
		expect(
			maxDifference(colors, Float64Array.from(data.colors.subarray(0, data.count * 3))),
		).toBeLessThanOrEqual(
			// Interleaved colours have the coord's type; 32-bit and Float64 ones arrive as Float32.
			layout === 'interleaved' ? 0.5 / TYPES[coordType][1] + 1e-7 : 0.5 / 255 + 1e-9,
		);
	});

	it('matches type names case-insensitively (the thesis writes UInt8)', async () => {
		const packed = packBinaryGeometry({ name: 'case', points: data.points, colors: data.colors });
		const element = packed.element
			.replace("coordType='Int16'", "coordType='int16'")
			.replace("colorType='Uint8'", "colorType='UInt8'");
		const result = await load({ ...packed, element });
		expect(result.warnings.map(String)).toEqual([]);
		const [points] = drawables(result.scene);
		expect(points.geometry.attributes.color.array).toBeInstanceOf(Uint8Array);
		expect(points.geometry.attributes.position.array).toBeInstanceOf(Int16Array);
	});

	it('costs 9 GPU bytes per point for Int16×3 + Uint8×3', async () => {
		const packed = packBinaryGeometry({ name: 'nine', points: data.points, colors: data.colors });
		const result = await load(packed);
		expect(result.stats.points).toBe(data.count);
		expect(result.stats.gpuBytes / result.stats.points).toBe(9);
		// After upload the CPU copies are released (keepBinaryData off), and the count stays.
		result.scene.traverse((object) => {
			for (const attribute of Object.values(object.geometry?.attributes ?? {}))
				attribute.onUploadCallback();
		});
		expect(computeStats(result.scene).gpuBytes).toBe(result.stats.gpuBytes);
		result.scene.traverse(
			(object) => object.geometry && expect(object.geometry.attributes.position.array).toBe(null),
		);
	});

	it('unsigned coords with 4 components are relative to the minimum corner, with 3 to position', async () => {
		for (const [layout, minCorner] of [
			['strided', true],
			['separate', false],
		]) {
			const packed = packBinaryGeometry({
				name: `u16_${layout}`,
				points: data.points,
				coordType: 'Uint16',
				layout,
			});
			const [points] = drawables((await load(packed)).scene);
			const expected = packed.position.map((p, k) => (minCorner ? p - packed.size[k] / 2 : p));
			expect([
				points.matrix.elements[12],
				points.matrix.elements[13],
				points.matrix.elements[14],
			]).toEqual(expected);
		}
	});

	it('indexes with Uint16 and Uint32', async () => {
		const index = Array.from({ length: 60 }, (_, i) => (i * 7) % data.count);
		for (const indexType of ['Uint16', 'Uint32']) {
			const packed = packBinaryGeometry({
				name: `idx_${indexType}`,
				points: data.points,
				index,
				indexType,
			});
			const result = await load(packed);
			expect(result.warnings.map(String)).toEqual([]);
			const [points] = drawables(result.scene);
			expect(Array.from(points.geometry.index.array)).toEqual(index);
			expect(points.geometry.index.array).toBeInstanceOf(
				indexType === 'Uint16' ? Uint16Array : Uint32Array,
			);
			expect(result.stats.points).toBe(60);
		}
	});

	it('inflates compressed (gzip) buffers', async () => {
		const packed = packBinaryGeometry({
			name: 'gz',
			points: data.points,
			colors: data.colors,
			gzip: gzipSync,
			layout: 'interleaved',
		});
		const result = await load(packed);
		expect(result.warnings.map(String)).toEqual([]);
		const [points] = drawables(result.scene);
		const reference = referenceDecode(packed.attributes, inflated(packed.files, true), data.count);
		expect(maxDifference(decodedPositions(points), reference.positions)).toBeLessThan(1e-9);
	});

	it('takes compressed buffers that arrive already inflated (Content-Encoding)', async () => {
		const packed = packBinaryGeometry({ name: 'gz_plain', points: data.points });
		const element = packed.element.replace('/>', " compressed='true'/>");
		const result = await load({ ...packed, element });
		expect(result.warnings.map(String)).toEqual([]);
		expect(result.stats.points).toBe(data.count);
	});

	it('reads colours with rgbaColors, texture coordinates, and vertex ids', async () => {
		const packed = packBinaryGeometry({
			name: 'rgba',
			points: data.points,
			colors: data.colors,
			rgba: true,
			texCoords: data.texCoords,
			texCoordType: 'Uint16',
		});
		let result = await load(packed);
		let [points] = drawables(result.scene);
		const reference = referenceDecode(packed.attributes, packed.files, data.count);
		const color = points.geometry.attributes.color;
		expect(color.itemSize).toBe(4);
		expect(points.material.transparent).toBe(true);
		expect(
			maxDifference(
				Float64Array.from({ length: data.count * 4 }, (_, i) =>
					color.getComponent(Math.floor(i / 4), i % 4),
				),
				reference.colors,
			),
		).toBeLessThan(1e-6);
		const uv = points.geometry.attributes.uv;
		expect(uv.normalized).toBe(true);
		expect(
			maxDifference(
				Float64Array.from({ length: data.count * 2 }, (_, i) =>
					uv.getComponent(Math.floor(i / 2), i % 2),
				),
				reference.uvs,
			),
		).toBeLessThan(1e-9);

		// idsPerVertex: the texCoord buffer holds ids t[2i+1]·65536 + t[2i].
		result = await load({
			...packed,
			element: packed.element.replace('/>', " idsPerVertex='true'/>"),
		});
		[points] = drawables(result.scene);
		expect(points.geometry.attributes.uv).toBeUndefined();
		const raw = new Uint16Array(packed.files['rgba_texCoord.bin'].buffer.slice(0));
		const ids = Array.from({ length: data.count }, (_, i) => raw[2 * i + 1] * 65536 + raw[2 * i]);
		expect(Array.from(points.geometry.userData.vertexIds)).toEqual(ids);
	});
});

describe('BinaryGeometry normals', () => {
	const data = cloud(30, 7);
	// Normals are drawn on triangles (X3DOM never lights POINTS).
	const triangles = { vertexCount: [30], primType: ['TRIANGLES'] };
	const cases = [
		{
			normalEncoding: 'vector',
			normalType: 'Int8',
			coordType: 'Int16',
			layout: 'separate',
			tolerance: 0.02,
		},
		{
			normalEncoding: 'vector',
			normalType: 'Int16',
			coordType: 'Int16',
			layout: 'separate',
			tolerance: 1e-3,
		},
		{
			normalEncoding: 'vector',
			normalType: 'Float32',
			coordType: 'Int16',
			layout: 'separate',
			tolerance: 1e-6,
		},
		{
			normalEncoding: 'vector',
			normalType: 'Int16',
			coordType: 'Int16',
			layout: 'interleaved',
			tolerance: 1e-3,
		},
		{
			normalEncoding: 'angles',
			normalType: 'Uint16',
			coordType: 'Int16',
			layout: 'separate',
			tolerance: 1e-3,
		},
		{
			normalEncoding: 'angles',
			normalType: 'Uint8',
			coordType: 'Int16',
			layout: 'separate',
			tolerance: 0.02,
		},
		{ normalEncoding: 'packed', coordType: 'Uint16', layout: 'strided', tolerance: 0.02 },
		{ normalEncoding: 'packed', coordType: 'Float32', layout: 'separate', tolerance: 0.02 },
	];
	it.each(cases)('$normalEncoding $normalType normals, $coordType $layout coords', async (c) => {
		const packed = packBinaryGeometry({
			name: `n_${sceneNumber}`,
			points: data.points,
			normals: data.normals,
			...c,
			...triangles,
		});
		const result = await load(packed, {
			shape: (element) =>
				`<Shape><Appearance><Material/></Appearance>${element.replace('/>', " solid='false'/>")}</Shape>`,
		});
		expect(result.warnings.map(String)).toEqual([]);
		const [mesh] = drawables(result.scene);
		expect(mesh.isMesh).toBe(true);
		expect(mesh.material.type).toBe('MeshPhongMaterial');
		const reference = referenceDecode(packed.attributes, packed.files, data.count);
		// As lit: through the inverse transpose of the dequantisation (a non-uniform scale here).
		expect(maxDifference(decodedNormals(mesh), reference.normals)).toBeLessThan(c.tolerance);
		// And the original normals within the encoding's step (θ, φ in bytes: π/255).
		const angleStep = c.normalEncoding === 'vector' ? 0 : Math.PI / 255;
		expect(maxDifference(decodedNormals(mesh), data.normals)).toBeLessThan(
			c.tolerance + 2 * angleStep,
		);
		expect(mesh.geometry.attributes.normal.normalized).toBe(
			c.normalType !== 'Float32' || c.normalEncoding !== 'vector',
		);
	});

	it('uploads normals as they are when the scale is uniform', async () => {
		const packed = packBinaryGeometry({
			name: 'uniform',
			points: data.points,
			normals: data.normals,
			normalType: 'Int8',
			size: [12, 12, 12],
			...triangles,
		});
		const [mesh] = drawables((await load(packed)).scene);
		const normal = mesh.geometry.attributes.normal;
		expect(normal.array.buffer.byteLength).toBe(packed.files['uniform_normal.bin'].byteLength);
		expect(Array.from(normal.array)).toEqual(
			Array.from(new Int8Array(packed.files['uniform_normal.bin'].buffer.slice(0))),
		);
	});

	it('computes normals for lit triangles without them: smooth, or flat with normalPerVertex false', async () => {
		// Two triangles folded along an edge, as a strip.
		const points = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1];
		const packed = packBinaryGeometry({
			name: 'fold',
			points,
			vertexCount: [4],
			primType: ['TRIANGLESTRIP'],
		});
		const flatElement = packed.element.replace('/>', " normalPerVertex='false'/>");
		const [smooth] = drawables((await load(packed)).scene);
		const [flat] = drawables((await load({ ...packed, element: flatElement })).scene);
		expect(smooth.geometry.index.count).toBe(6);
		expect(flat.geometry.index).toBeNull();
		const normals = decodedNormals(flat);
		// Face normals of (0,1,2) and (2,1,3) in decoded space, wound counter-clockwise.
		const face = (a, b, c) => {
			const u = [0, 1, 2].map((k) => points[b * 3 + k] - points[a * 3 + k]);
			const v = [0, 1, 2].map((k) => points[c * 3 + k] - points[a * 3 + k]);
			const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
			const l = Math.hypot(...n);
			return n.map((x) => x / l);
		};
		const expected = [
			...face(0, 1, 2),
			...face(0, 1, 2),
			...face(0, 1, 2),
			...face(2, 1, 3),
			...face(2, 1, 3),
			...face(2, 1, 3),
		];
		expect(maxDifference(normals, expected)).toBeLessThan(1e-4);
		// Smooth: at the shared vertices 1 and 2, both faces weighted by their area (as three.js does).
		const cross = (a, b, c) => face(a, b, c).map((x) => x * area(a, b, c) * 2);
		const area = (a, b, c) => {
			const u = [0, 1, 2].map((k) => points[b * 3 + k] - points[a * 3 + k]);
			const v = [0, 1, 2].map((k) => points[c * 3 + k] - points[a * 3 + k]);
			return (
				Math.hypot(
					u[1] * v[2] - u[2] * v[1],
					u[2] * v[0] - u[0] * v[2],
					u[0] * v[1] - u[1] * v[0],
				) / 2
			);
		};
		const sum = cross(0, 1, 2).map((x, k) => x + cross(2, 1, 3)[k]);
		const l = Math.hypot(...sum);
		expect(
			maxDifference(
				decodedNormals(smooth).subarray(3, 6),
				sum.map((x) => x / l),
			),
		).toBeLessThan(1e-4);
	});

	it('reads no normals for points (X3DOM never lights POINTS) unless pointLighting is normals', async () => {
		const packed = packBinaryGeometry({
			name: 'ptn',
			points: data.points,
			normals: data.normals,
			normalEncoding: 'packed',
			coordType: 'Uint16',
			layout: 'strided',
		});
		let [points] = drawables((await load(packed)).scene);
		expect(points.geometry.attributes.normal).toBeUndefined();
		[points] = drawables((await load(packed, { options: { pointLighting: 'normals' } })).scene);
		const reference = referenceDecode(packed.attributes, packed.files, data.count);
		expect(maxDifference(decodedNormals(points), reference.normals)).toBeLessThan(0.02);
		expect(points.material.lighting).toBe('normals');
	});
});
