// TriangleSet, IndexedTriangleSet and the strip and fan sets through the real
// loader, against 19775-1 11.4 (see the handlers' comment for colorPerVertex).
import { describe, expect, it } from 'vitest';
import { DoubleSide } from 'three';
import { dot, load, loadMesh, messages, normalize, triangles } from './support/geometry.js';

const shape = (type, attributes, children) =>
	`<Shape><Appearance><Material/></Appearance><${type} ${attributes}>${children}</${type}></Shape>`;
const expectVector = (actual, expected, digits = 6) =>
	expected.forEach((value, i) => expect(actual[i]).toBeCloseTo(value, digits));

// A zigzag strip in the xy plane: 0 (0,0) 1 (0,1) 2 (1,0) 3 (1,1) 4 (2,0) 5 (2,1) 6 (3,0).
const ZIGZAG = '<Coordinate point="0 0 0  0 1 0  1 0 0  1 1 0  2 0 0  2 1 0  3 0 0"/>';
// The same strip read right to left in the right order for ccw: v0 (0,1) v1 (0,0) v2 (1,1)…
const STRIP = '<Coordinate point="0 1 0  0 0 0  1 1 0  1 0 0  2 1 0  2 0 0  3 1 0"/>';
// A fan around the origin: 0 (0,0) then points counterclockwise.
const FAN = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0  -1 1 0  -1 0 0"/>';

describe('TriangleSet', () => {
	it('makes a triangle of every three coordinates, warns about the rest, faceted by default', async () => {
		const { result, geometry } = await loadMesh(
			shape(
				'TriangleSet',
				'',
				'<Coordinate point="0 0 0  1 0 0  0 1 0  0 0 0  0 1 0  0 0 -1  5 5 5"/>',
			),
		);
		expect(messages(result)).toEqual([
			expect.stringMatching(
				/TriangleSet .*field coord: 7 coordinates are not a multiple of 3; the last 1 ignored/,
			),
		]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(2);
		expectVector(tris[0].normal, [0, 0, 1]);
		expectVector(tris[1].normal, [-1, 0, 0]);
		for (const t of tris) for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
	});

	it('colours per triangle with colorPerVertex FALSE, per vertex otherwise; ccw FALSE flips', async () => {
		const coords = '<Coordinate point="0 0 0  1 0 0  0 1 0  2 0 0  3 0 0  2 1 0"/>';
		const perTriangle = await loadMesh(
			shape(
				'TriangleSet',
				'colorPerVertex="false" ccw="false" solid="false"',
				`${coords}<Color color="1 0 0  0 0 1"/>`,
			),
		);
		const tris = triangles(perTriangle.geometry);
		for (const t of tris) {
			for (const c of t.color) expect(c).toEqual(t.centroid[0] < 1 ? [1, 0, 0] : [0, 0, 1]);
			expectVector(t.normal, [0, 0, -1]);
			for (const n of t.n) expectVector(n, [0, 0, -1]);
		}
		expect(perTriangle.mesh.material.side).toBe(DoubleSide);
		const perVertex = await loadMesh(
			shape(
				'TriangleSet',
				'',
				`${coords}<Color color="1 0 0  0 1 0  0 0 1  1 0 0  0 1 0  0 0 1"/>`,
			),
		);
		for (const t of triangles(perVertex.geometry)) {
			t.color.forEach((c, k) => {
				const [x, y] = t.p[k];
				expect(c).toEqual(y === 1 ? [0, 0, 1] : x === 0 || x === 2 ? [1, 0, 0] : [0, 1, 0]);
			});
		}
		const tooFew = await load(
			shape('TriangleSet', 'colorPerVertex="false"', `${coords}<Color color="1 0 0"/>`),
		);
		expect(messages(tooFew)[0]).toMatch(
			/field color: 1 colours for 2 triangles \(one per triangle\); colours left out/,
		);
	});
});

describe('IndexedTriangleSet', () => {
	// Two triangles folded along the y axis (edge 0–1), 90° apart.
	const FOLD = '<Coordinate point="0 0 0  0 1 0  1 0 0  0 0 1"/>';

	it('smooths shared vertices when normalPerVertex, facets otherwise', async () => {
		const smooth = await loadMesh(shape('IndexedTriangleSet', 'index="0 2 1  0 1 3"', FOLD));
		expect(smooth.result.warnings).toEqual([]);
		const tris = triangles(smooth.geometry);
		expect(tris.length).toBe(2);
		expectVector(tris[0].normal, [0, 0, 1]);
		expectVector(tris[1].normal, [1, 0, 0]);
		const average = normalize([1, 0, 1]);
		for (const t of tris) {
			t.p.forEach((p, k) => {
				if (p[0] === 0 && p[2] === 0) expectVector(t.n[k], average);
				else expectVector(t.n[k], t.normal);
			});
		}
		expect(smooth.geometry.attributes.position.count).toBe(4); // the fold's vertices shared
		const flat = await loadMesh(
			shape('IndexedTriangleSet', 'normalPerVertex="false" index="0 2 1  0 1 3"', FOLD),
		);
		for (const t of triangles(flat.geometry)) for (const n of t.n) expectVector(n, t.normal);
	});

	it('leaves out a triangle with an index out of range and warns about leftover indices', async () => {
		const result = await load(
			shape('IndexedTriangleSet', 'index="0 2 1  0 1 4  0 1 3  2 3"', FOLD),
		);
		const text = messages(result).join('\n');
		expect(text).toMatch(/field index: 11 indices are not a multiple of 3; the last 2 ignored/);
		expect(text).toMatch(
			/field index: index 4 at position 5 is out of range \(4 coordinates\); 1 triangle with bad indices left out, 2 kept/,
		);
		expect(result.stats.triangles).toBe(2);
	});

	it('uses given normals per vertex (by index) and per triangle', async () => {
		const normals = '<Normal vector="1 0 0  0 1 0  0 0 1  0.6 0.8 0"/>';
		const perVertex = await loadMesh(
			shape('IndexedTriangleSet', 'index="0 2 1  0 1 3"', FOLD + normals),
		);
		const table = [
			[1, 0, 0],
			[0, 1, 0],
			[0, 0, 1],
			[0.6, 0.8, 0],
		];
		const id = (p) => (p[1] === 1 ? 1 : p[0] === 1 ? 2 : p[2] === 1 ? 3 : 0);
		for (const t of triangles(perVertex.geometry))
			t.n.forEach((n, k) => expectVector(n, table[id(t.p[k])]));
		const perTriangle = await loadMesh(
			shape('IndexedTriangleSet', 'normalPerVertex="false" index="0 2 1  0 1 3"', FOLD + normals),
		);
		triangles(perTriangle.geometry).forEach((t, i) =>
			t.n.forEach((n) => expectVector(n, table[i])),
		);
	});
});

describe('strips and fans', () => {
	const allFacing = (tris, z) => {
		for (const t of tris) expectVector(t.normal, [0, 0, z]);
	};

	it('TriangleStripSet alternates the winding so a planar strip faces one way', async () => {
		const { result, geometry } = await loadMesh(
			shape('TriangleStripSet', 'stripCount="4 3"', STRIP),
		);
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(3);
		allFacing(tris, 1);
		// The second strip starts at coordinate 4.
		expect(tris[2].p).toContainEqual([2, 1, 0]);
	});

	it('TriangleStripSet warns about strips of fewer than 3 vertices and counts beyond the coordinates', async () => {
		const result = await load(shape('TriangleStripSet', 'stripCount="2 3 5"', STRIP));
		const text = messages(result).join('\n');
		expect(text).toMatch(
			/field stripCount: strip 2 needs coordinates up to 10, there are 7; it and the 0 strips after it left out/,
		);
		expect(text).toMatch(/field stripCount: 1 strip of fewer than 3 vertices skipped/);
		expect(result.stats.triangles).toBe(1);
	});

	it('TriangleFanSet turns around the first vertex of each fan', async () => {
		const { geometry } = await loadMesh(shape('TriangleFanSet', 'fanCount="6"', FAN));
		const tris = triangles(geometry);
		expect(tris.length).toBe(4);
		allFacing(tris, 1);
		for (const t of tris) expect(t.p[0]).toEqual([0, 0, 0]);
	});

	it('IndexedTriangleStripSet and IndexedTriangleFanSet split index at -1', async () => {
		const strip = await loadMesh(
			shape('IndexedTriangleStripSet', 'index="1 0 3 2 -1 3 2 5 4 -1"', ZIGZAG),
		);
		const stripTris = triangles(strip.geometry);
		expect(stripTris.length).toBe(4);
		allFacing(stripTris, 1); // 1 (0,1) 0 (0,0) 3 (1,1): counterclockwise seen from +Z
		const fan = await loadMesh(shape('IndexedTriangleFanSet', 'index="0 1 2 3 -1 0 3 4 5"', FAN));
		const fanTris = triangles(fan.geometry);
		expect(fanTris.length).toBe(4);
		allFacing(fanTris, 1);
		const bad = await load(shape('IndexedTriangleFanSet', 'index="0 1 2 9 -1 0 1"', FAN));
		const text = messages(bad).join('\n');
		expect(text).toMatch(
			/field index: index 9 at position 3 is out of range \(6 coordinates\); 1 triangle with bad indices left out, 1 kept/,
		);
		expect(text).toMatch(/field index: 1 fan of fewer than 3 vertices skipped/);
	});

	it('smooth normals along a folded strip, default texture coordinates, colours per vertex', async () => {
		// A strip folded along x = 1 (the second half rises): normals at the fold averaged.
		const folded = '<Coordinate point="0 1 0  0 0 0  1 1 0  1 0 0  2 1 1  2 0 1"/>';
		const { geometry } = await loadMesh(
			shape(
				'TriangleStripSet',
				'stripCount="6"',
				`${folded}<Color color="1 0 0  1 0 0  0 1 0  0 1 0  0 0 1  0 0 1"/>`,
			),
		);
		const tris = triangles(geometry);
		expect(tris.length).toBe(4);
		for (const t of tris) {
			t.p.forEach((p, k) => {
				if (p[0] === 1) expect(t.n[k][0]).toBeLessThan(-0.1); // between +Z and the rising half's normal
				expect(t.color[k]).toEqual(p[0] === 0 ? [1, 0, 0] : p[0] === 1 ? [0, 1, 0] : [0, 0, 1]);
				expect(t.uv[k][0]).toBeCloseTo(p[0] / 2, 6); // S along x (the longest side)
			});
		}
	});
});
