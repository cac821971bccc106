// BinaryGeometry with bad input: each problem is reported with the node, the
// URL and the numbers that disagree; that shape is left out, the rest loads.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Matrix4 } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { packBinaryGeometry } from '../support/binary-writer.js';
import { decodedPositions, drawables, openSite, sceneWith } from '../support/binary-serve.js';

let site;
beforeAll(async () => {
	site = await openSite();
});
afterAll(() => site?.close());

const line = (count) =>
	Float64Array.from({ length: count * 3 }, (_, i) => (i % 3 === 0 ? i / 3 : i % 3));

/** A scene with the bad shape and a good one next to it. */
async function loadWithNeighbour(bad, files = {}) {
	const good = packBinaryGeometry({ name: 'good', points: line(5) });
	const name = `errors${Math.random().toString(36).slice(2)}.x3d`;
	await site.write({
		...good.files,
		...files,
		[name]: sceneWith(bad, `<Shape DEF='Good'>${good.element}</Shape>`),
	});
	const result = await new X3DLoader().loadAsync(site.url + name);
	const objects = drawables(result.scene);
	return { result, objects, messages: result.warnings.map(String) };
}

function expectLeftOut({ objects, result }) {
	// Only the neighbour is drawn.
	expect(objects.length).toBe(1);
	expect(objects[0].parent.name === 'Good' || objects[0].name === 'Good').toBe(true);
	expect(result.stats.points).toBe(5);
}

describe('BinaryGeometry bad input', () => {
	it('a .bin shorter than vertexCount', async () => {
		const packed = packBinaryGeometry({ name: 'a', points: line(1234), vertexCount: [2000] });
		const run = await loadWithNeighbour(packed.element, packed.files);
		expectLeftOut(run);
		expect(run.result.warnings[0].severity).toBe('error');
		expect(run.result.warnings[0].node).toBe('BinaryGeometry');
		expect(run.messages[0]).toMatch(
			/BinaryGeometry .*coord 'a_coord\.bin' holds 1,234 vertices, vertexCount says 2,000/,
		);
	});

	it('a colour file shorter than the vertices', async () => {
		const packed = packBinaryGeometry({
			name: 'shortcolor',
			points: line(10),
			colors: new Float64Array(30).fill(0.5),
		});
		packed.files['shortcolor_color.bin'] = packed.files['shortcolor_color.bin'].subarray(0, 21);
		const run = await loadWithNeighbour(packed.element, packed.files);
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(
			/color 'shortcolor_color\.bin' holds 7 vertices, vertexCount says 10/,
		);
	});

	it('a length that is not a whole number of elements', async () => {
		const packed = packBinaryGeometry({ name: 'odd', points: line(10) });
		packed.files['odd_coord.bin'] = packed.files['odd_coord.bin'].subarray(0, 59);
		const run = await loadWithNeighbour(packed.element, packed.files);
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(
			/coord 'odd_coord\.bin' has 59 bytes, not a whole number of Int16 values \(2 bytes each\)/,
		);
	});

	it('a length that is not a whole number of vertices', async () => {
		// RGBA bytes for 10 vertices read as RGB: 40 bytes are 13⅓ colours.
		const packed = packBinaryGeometry({
			name: 'rgb',
			points: line(10),
			colors: new Float64Array(40).fill(0.5),
			rgba: true,
		});
		const element = packed.element.replace(" rgbaColors='true'", '');
		const run = await loadWithNeighbour(element, packed.files);
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(
			/color 'rgb_color\.bin' has 40 Uint8 values, not a whole number of 3-component vertices/,
		);
	});

	it('an index pointing past the last vertex', async () => {
		const packed = packBinaryGeometry({ name: 'idx', points: line(40), index: [0, 1, 2, 50, 3] });
		const run = await loadWithNeighbour(packed.element, packed.files);
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(
			/coord 'idx_coord\.bin' holds 40 vertices, index 'idx_index\.bin' points at vertex 50/,
		);
	});

	it('an unknown type name', async () => {
		const packed = packBinaryGeometry({ name: 'type', points: line(4) });
		const run = await loadWithNeighbour(
			packed.element.replace("coordType='Int16'", "coordType='Int12'"),
			packed.files,
		);
		expectLeftOut(run);
		expect(run.result.warnings[0].field).toBe('coordType');
		expect(run.messages[0]).toMatch(
			/unknown coordType 'Int12' \(expected one of Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64\)/,
		);
	});

	it('size with a negative axis', async () => {
		const packed = packBinaryGeometry({ name: 'neg', points: line(4), size: [3, -2, 1] });
		const run = await loadWithNeighbour(packed.element, packed.files);
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(/field size: size 3 -2 1 has a negative y axis/);
	});

	it('a gzip stream that does not inflate', async () => {
		const packed = packBinaryGeometry({ name: 'gz', points: line(4) });
		const broken = new Uint8Array(40).fill(7);
		broken.set([0x1f, 0x8b, 8, 0]);
		const run = await loadWithNeighbour(packed.element.replace('/>', " compressed='true'/>"), {
			...packed.files,
			'gz_coord.bin': broken,
		});
		expectLeftOut(run);
		expect(run.messages[0]).toMatch(/coord 'gz_coord\.bin' does not inflate as gzip/);
	});

	it('a missing file: a warning naming it', async () => {
		const packed = packBinaryGeometry({ name: 'gone', points: line(4) });
		const run = await loadWithNeighbour(packed.element, {});
		expectLeftOut(run);
		expect(run.result.warnings[0].field).toBe('coord');
		expect(run.messages[0]).toMatch(/could not load gone_coord\.bin/);
	});

	it('a missing colour file: drawn without colours', async () => {
		const packed = packBinaryGeometry({
			name: 'nocolor',
			points: line(4),
			colors: new Float64Array(12),
		});
		delete packed.files['nocolor_color.bin'];
		const run = await loadWithNeighbour(packed.element, packed.files);
		expect(run.objects.length).toBe(2);
		expect(run.messages).toHaveLength(1);
		expect(run.messages[0]).toMatch(/field color: could not load nocolor_color\.bin/);
		expect(run.objects[0].geometry.attributes.color).toBeUndefined();
	});

	it('a zero-size axis (a flat cloud) is valid and divides by nothing', async () => {
		const points = Float64Array.from({ length: 30 }, (_, i) => (i % 3 === 2 ? 7.5 : (i * 37) % 11));
		for (const coordType of ['Int16', 'Uint16']) {
			const packed = packBinaryGeometry({ name: `flat${coordType}`, points, coordType });
			expect(packed.size[2]).toBe(0);
			// Junk on the flat axis, which X3DOM ignores (size 0 · v): still drawn at the centre.
			const coords = new (coordType === 'Int16' ? Int16Array : Uint16Array)(
				packed.files[`flat${coordType}_coord.bin`].buffer.slice(0),
			);
			for (let i = 2; i < coords.length; i += 3) coords[i] = 1000 + i;
			packed.files[`flat${coordType}_coord.bin`] = new Uint8Array(coords.buffer);
			const run = await loadWithNeighbour(packed.element, packed.files);
			expect(run.messages).toEqual([]);
			const flat = run.objects[0];
			expect(flat.matrix.elements.every(Number.isFinite)).toBe(true);
			expect(flat.matrix.determinant()).not.toBe(0);
			expect(new Matrix4().copy(flat.matrix).invert().elements.every(Number.isFinite)).toBe(true);
			const decoded = decodedPositions(flat);
			for (let i = 0; i < 10; i++) expect(decoded[i * 3 + 2]).toBe(7.5);
			expect(
				flat.geometry.boundingBox.getSize(new flat.geometry.boundingBox.min.constructor()).z,
			).toBe(0);
		}
	});
});
