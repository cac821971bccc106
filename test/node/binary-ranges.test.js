// BinaryGeometry's list-valued vertexCount / primType: consecutive ranges, each
// drawn with its primitive (GL's rules for strips, fans and loops), as X3DOM does.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { packBinaryGeometry } from '../support/binary-writer.js';
import { drawables, openSite, sceneWith } from '../support/binary-serve.js';

let site;
beforeAll(async () => {
	site = await openSite();
});
afterAll(() => site?.close());

const vertices = (count) =>
	Float64Array.from({ length: count * 3 }, (_, i) => Math.sin(i * 1.7) * 10);

/** Vertex numbers in the order an object draws them. */
function drawnVertices(object) {
	const { index, drawRange, attributes } = object.geometry;
	const total = index ? index.count : attributes.position.count;
	const end = Math.min(total, drawRange.start + drawRange.count);
	const out = [];
	for (let e = drawRange.start; e < end; e++) out.push(index ? index.getX(e) : e);
	return out;
}

const chunk = (list, size) =>
	Array.from({ length: list.length / size }, (_, i) => list.slice(i * size, i * size + size));

/** GL's primitives for one range of element numbers `e` (docs/design.md §2: ranges are consecutive). */
function glPrimitives(mode, e) {
	const out = [];
	if (mode === 'TRIANGLES')
		for (let i = 0; i + 2 < e.length; i += 3) out.push([e[i], e[i + 1], e[i + 2]]);
	if (mode === 'TRIANGLESTRIP')
		for (let i = 0; i + 2 < e.length; i++)
			out.push(i % 2 ? [e[i + 1], e[i], e[i + 2]] : [e[i], e[i + 1], e[i + 2]]);
	if (mode === 'TRIANGLEFAN')
		for (let i = 1; i + 1 < e.length; i++) out.push([e[0], e[i], e[i + 1]]);
	if (mode === 'LINES') for (let i = 0; i + 1 < e.length; i += 2) out.push([e[i], e[i + 1]]);
	if (mode === 'LINESTRIP' || mode === 'LINELOOP')
		for (let i = 0; i + 1 < e.length; i++) out.push([e[i], e[i + 1]]);
	if (mode === 'LINELOOP') out.push([e[e.length - 1], e[0]]);
	if (mode === 'POINTS') for (const v of e) out.push([v]);
	return out;
}

async function load(packed, extra = '') {
	const name = `ranges${Math.random().toString(36).slice(2)}.x3d`;
	await site.write({
		...packed.files,
		[name]: sceneWith(packed.element.replace('/>', ` ${extra}/>`)),
	});
	return new X3DLoader().loadAsync(site.url + name);
}

describe('BinaryGeometry primType lists', () => {
	const modes = [
		'TRIANGLES',
		'TRIANGLESTRIP',
		'TRIANGLEFAN',
		'LINESTRIP',
		'LINELOOP',
		'LINES',
		'POINTS',
	];
	const counts = [3, 5, 5, 3, 4, 4, 2];
	const total = counts.reduce((a, b) => a + b, 0);

	/** Expected primitives per three.js kind, from the element list (identity, or an index). */
	function expected(elements) {
		const byKind = { triangles: [], lines: [], points: [] };
		let start = 0;
		modes.forEach((mode, i) => {
			const kind = mode.startsWith('TRIANGLE')
				? 'triangles'
				: mode.startsWith('LINE')
					? 'lines'
					: 'points';
			byKind[kind].push(...glPrimitives(mode, elements.slice(start, start + counts[i])));
			start += counts[i];
		});
		return byKind;
	}

	for (const indexed of [false, true]) {
		it(`draws every range with its primitive${indexed ? ', through an index' : ''}`, async () => {
			const count = 30;
			const index = indexed
				? Array.from({ length: total }, (_, i) => (i * 11 + 3) % count)
				: undefined;
			const packed = packBinaryGeometry({
				name: `lists${indexed}`,
				points: vertices(indexed ? count : total),
				index,
				vertexCount: counts,
				primType: modes,
			});
			const result = await load(packed);
			expect(result.warnings.map(String)).toEqual([]);
			const objects = drawables(result.scene);
			expect(objects.map((o) => o.type)).toEqual(['Mesh', 'LineSegments', 'Points']);
			expect(objects.map((o) => o.material.type)).toEqual([
				'MeshPhongMaterial',
				'LineBasicMaterial',
				'PointsMaterial',
			]);
			const want = expected(index ?? Array.from({ length: total }, (_, i) => i));
			expect(chunk(drawnVertices(objects[0]), 3)).toEqual(want.triangles);
			expect(chunk(drawnVertices(objects[1]), 2)).toEqual(want.lines);
			expect(chunk(drawnVertices(objects[2]), 1)).toEqual(want.points);
			// One set of attributes for all three.
			expect(new Set(objects.map((o) => o.geometry.attributes.position)).size).toBe(1);
			expect(result.stats.triangles).toBe(want.triangles.length);
			expect(result.stats.lines).toBe(want.lines.length);
			expect(result.stats.points).toBe(want.points.length);
		});
	}

	it('draws plain ranges as draw ranges of the vertices, without a new index', async () => {
		// With normals in the file (without, lit triangles get computed ones over a new index).
		const normals = Float64Array.from({ length: 33 }, (_, i) => (i % 3 === 2 ? 1 : 0));
		const packed = packBinaryGeometry({
			name: 'plain',
			points: vertices(11),
			normals,
			vertexCount: [6, 5],
			primType: ['TRIANGLES', 'POINTS'],
		});
		const [mesh, points] = drawables((await load(packed)).scene);
		expect(mesh.geometry.index).toBeNull();
		expect(points.geometry.index).toBeNull();
		expect([points.geometry.drawRange.start, points.geometry.drawRange.count]).toEqual([6, 5]);
		expect(drawnVertices(mesh)).toEqual([0, 1, 2, 3, 4, 5]);
	});

	it('with an index and vertexCount 0, draws the whole index', async () => {
		const index = [3, 2, 1, 0, 4];
		const packed = packBinaryGeometry({
			name: 'zero',
			points: vertices(5),
			index,
			vertexCount: [0],
		});
		const [points] = drawables((await load(packed)).scene);
		expect(drawnVertices(points)).toEqual(index);
	});

	it('turns the winding with ccw false', async () => {
		const packed = packBinaryGeometry({
			name: 'ccw',
			points: vertices(4),
			vertexCount: [4],
			primType: ['TRIANGLESTRIP'],
		});
		const [mesh] = drawables((await load(packed, "ccw='false'")).scene);
		expect(chunk(drawnVertices(mesh), 3)).toEqual(
			glPrimitives('TRIANGLESTRIP', [0, 1, 2, 3]).map(([a, b, c]) => [a, c, b]),
		);
	});

	it('says when primType is shorter than vertexCount, or unknown', async () => {
		const packed = packBinaryGeometry({
			name: 'short',
			points: vertices(6),
			vertexCount: [3, 3],
			primType: ['TRIANGLES'],
		});
		let result = await load(packed);
		expect(result.warnings.map(String).join('\n')).toMatch(
			/2 vertexCount entries but 1 primType: the last primType is repeated/,
		);
		expect(result.stats.triangles).toBe(2);
		result = await load({
			...packed,
			element: packed.element.replace('"TRIANGLES"', '"QUADS" "TRIANGLES"'),
		});
		expect(result.warnings.map(String).join('\n')).toMatch(
			/unknown primType 'QUADS' drawn as TRIANGLES/,
		);
		expect(result.stats.triangles).toBe(2);
	});
});
