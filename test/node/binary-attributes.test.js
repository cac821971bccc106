// x3d-pack's extra BinaryGeometry buffers (MetadataSet `x3d-pack:attributes`,
// docs/point-octree.md) as named, non-normalized BufferAttributes: values as
// written, the loader option `binaryAttributes`, and bad declarations or
// files reported like the node's own buffers.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { drawables, openSite, sceneWith } from '../support/binary-serve.js';

let site;
beforeAll(async () => {
	site = await openSite();
});
afterAll(() => site?.close());

const bytes = (typed) => new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
const COUNT = 4;
const FILES = {
	'p.bin': bytes(new Int16Array([0, 0, 0, 100, 0, 0, 0, 100, 0, 0, 0, 100])),
	'intensity.bin': bytes(new Uint16Array([1, 200, 65535, 4])),
	'class.bin': bytes(new Uint8Array([2, 6, 9, 2])),
	'time.bin': bytes(new Float64Array([1e8 + 0.5, 1e8 + 1, 1e8 + 1.5, 1e8 + 2])),
	'pair.bin': bytes(new Int8Array([-1, 1, -2, 2, -3, 3, -4, 4])),
	'short.bin': bytes(new Uint16Array([1, 2, 3])),
	// Format version 2: a node's attributes in one file, each block at a multiple of 8 bytes; the
	// bytes after the Uint16 block read as Float64 would be NaN.
	'att.bin': concat(
		new Float64Array([1e8 + 0.5, 1e8 + 1, 1e8 + 1.5, 1e8 + 2]),
		new Uint16Array([1, 200, 65535, 4]),
		new Uint32Array([0xffffffff, 0]),
		new Uint8Array([2, 6, 9, 2, 0xff, 0xff, 0xff, 0xff]),
	),
};

function concat(...arrays) {
	const out = new Uint8Array(arrays.reduce((n, a) => n + a.byteLength, 0));
	let at = 0;
	for (const a of arrays) {
		out.set(bytes(a), at);
		at += a.byteLength;
	}
	return out;
}

function shape(attributes) {
	const entries = attributes
		.map(
			([name, value]) => `<MetadataString containerField='value' name='${name}' value='${value}'/>`,
		)
		.join('');
	return `<Shape><Appearance><Material/></Appearance><BinaryGeometry primType='"POINTS"' vertexCount='${COUNT}' position='0 0 0' size='1 1 1' coord='p.bin' coordType='Int16'>
<MetadataSet containerField='metadata' name='x3d-pack:attributes'>${entries}</MetadataSet></BinaryGeometry></Shape>`;
}

async function load(attributes, options = {}) {
	const name = `attributes${Math.random().toString(36).slice(2)}.x3d`;
	await site.write({ ...FILES, [name]: sceneWith(shape(attributes)) });
	const result = await new X3DLoader().setOptions(options).loadAsync(site.url + name);
	return { result, objects: drawables(result.scene), messages: result.warnings.map(String) };
}

const ALL = [
	['intensity', '"intensity.bin" "Uint16" "1"'],
	['classification', '"class.bin" "UInt8" "1"'],
	['gpsTime', '"time.bin" "Float64" "1"'],
	['pair', '"pair.bin" "Int8" "2"'],
];

describe('BinaryGeometry: x3d-pack:attributes', () => {
	it('become BufferAttributes of their names, values as written, not normalized', async () => {
		const { objects, messages } = await load(ALL);
		expect(messages).toEqual([]);
		const { attributes } = objects[0].geometry;
		expect(Object.keys(attributes).sort()).toEqual([
			'classification',
			'gpsTime',
			'intensity',
			'pair',
			'position',
		]);
		expect(attributes.intensity.array).toBeInstanceOf(Uint16Array);
		expect(Array.from(attributes.intensity.array)).toEqual([1, 200, 65535, 4]);
		expect(attributes.intensity.normalized).toBe(false);
		expect(Array.from(attributes.classification.array)).toEqual([2, 6, 9, 2]);
		expect(attributes.pair.itemSize).toBe(2);
		expect(Array.from(attributes.pair.array)).toEqual([-1, 1, -2, 2, -3, 3, -4, 4]);
		// Float64 cannot be uploaded: a Float32 copy (the GPU's precision).
		expect(attributes.gpsTime.array).toBeInstanceOf(Float32Array);
		expect(Array.from(attributes.gpsTime.array)).toEqual(
			[1e8 + 0.5, 1e8 + 1, 1e8 + 1.5, 1e8 + 2].map(Math.fround),
		);
	});

	it("binaryAttributes: 'none' or a list leaves the others out (nothing fetched for them)", async () => {
		const none = await load(ALL, { binaryAttributes: 'none' });
		expect(Object.keys(none.objects[0].geometry.attributes)).toEqual(['position']);
		const some = await load(ALL, { binaryAttributes: ['classification'] });
		expect(Object.keys(some.objects[0].geometry.attributes).sort()).toEqual([
			'classification',
			'position',
		]);
	});

	it('a declaration that cannot be read, or a missing file, leaves that attribute out with a warning', async () => {
		const { objects, messages } = await load([
			['intensity', '"intensity.bin" "Uint17" "1"'],
			['classification', '"class.bin" "Uint8" "7"'],
			['position', '"class.bin" "Uint8" "1"'],
			['gone', '"missing.bin" "Uint8" "1"'],
			['pair', '"pair.bin" "Int8" "2"'],
		]);
		expect(Object.keys(objects[0].geometry.attributes).sort()).toEqual(['pair', 'position']);
		expect(messages).toEqual([
			expect.stringMatching(
				/BinaryGeometry.*x3d-pack:attributes 'intensity': unknown type 'Uint17'.*the attribute is left out/,
			),
			expect.stringMatching(/'classification': 7 components is not 1 to 4/),
			expect.stringMatching(/'position': the name is the geometry's own/),
			expect.stringMatching(/could not load missing\.bin/),
		]);
	});

	it("blocks of one file (file#offset+stride): each attribute reads its vertices' values alone", async () => {
		const { objects, messages } = await load([
			['gpsTime', '"att.bin#0+8" "Float64" "1"'],
			['intensity', '"att.bin#32+2" "Uint16" "1"'],
			['classification', '"att.bin#48+1" "Uint8" "1"'],
		]);
		expect(messages).toEqual([]);
		const { attributes } = objects[0].geometry;
		expect(Array.from(attributes.intensity.array)).toEqual([1, 200, 65535, 4]);
		expect(Array.from(attributes.classification.array)).toEqual([2, 6, 9, 2]);
		expect(Array.from(attributes.gpsTime.array)).toEqual(
			[1e8 + 0.5, 1e8 + 1, 1e8 + 1.5, 1e8 + 2].map(Math.fround),
		);
		expect(attributes.intensity.isInterleavedBufferAttribute).toBeFalsy();
	});

	it('a block that runs past the end of its file leaves the shape out', async () => {
		const { objects, messages } = await load([['intensity', '"att.bin#56+2" "Uint16" "1"']]);
		expect(objects).toHaveLength(0);
		expect(messages).toEqual([
			expect.stringMatching(
				/attribute 'intensity' 'att\.bin#56\+2' has 56 bytes, fewer than the 64 its 4 Uint16 values from value 28 need; the shape is left out/,
			),
		]);
	});

	it('a file shorter than vertexCount leaves the shape out, as for its own buffers', async () => {
		const { objects, messages } = await load([['intensity', '"short.bin" "Uint16" "1"']]);
		expect(objects).toHaveLength(0);
		expect(messages).toEqual([
			expect.stringMatching(
				/attribute 'intensity' 'short\.bin' holds 3 vertices, vertexCount says 4; the shape is left out/,
			),
		]);
	});
});
