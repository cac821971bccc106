// ElevationGrid through the real loader, against 19775-1 13.3.4.
import { describe, expect, it } from 'vitest';
import { dot, linear, load, loadMesh, messages, triangles } from './support/geometry.js';

const grid = (attributes, children = '') =>
	`<Shape><Appearance><Material/></Appearance><ElevationGrid ${attributes}>${children}</ElevationGrid></Shape>`;
const expectVector = (actual, expected, digits = 6) =>
	expected.forEach((value, i) => expect(actual[i]).toBeCloseTo(value, digits));

describe('ElevationGrid', () => {
	it('puts height[i + j·xDimension] at (i·xSpacing, h, j·zSpacing), two triangles a square, facing +Y', async () => {
		const { result, geometry } = await loadMesh(
			grid('xDimension="3" zDimension="2" xSpacing="2" zSpacing="0.5" height="0 1 2  3 4 5"'),
		);
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(4);
		for (const t of tris) {
			expect(t.normal[1]).toBeGreaterThan(0);
			for (const p of t.p) {
				const i = p[0] / 2;
				const j = p[2] / 0.5;
				expect(p[1]).toBe(i + 3 * j);
			}
		}
		const flipped = await loadMesh(
			grid('ccw="false" xDimension="2" zDimension="2" height="0 0 0 0"'),
		);
		for (const t of triangles(flipped.geometry)) {
			expect(t.normal[1]).toBeCloseTo(-1, 6);
			for (const n of t.n) expectVector(n, [0, -1, 0]);
		}
	});

	it('default texture coordinates: S = i / (xDimension − 1), T = j / (zDimension − 1)', async () => {
		const { geometry } = await loadMesh(
			grid('xDimension="3" zDimension="3" xSpacing="5" zSpacing="1" height="0 0 0 0 0 0 0 0 0"'),
		);
		for (const t of triangles(geometry)) {
			t.uv.forEach((uv, k) => expectVector(uv, [t.p[k][0] / 10, t.p[k][2] / 2]));
		}
	});

	it('creaseAngle: a ridge stays sharp below the angle between its sides and is smoothed above', async () => {
		// Two slopes of 45° meeting at x = 1: their normals are 90° apart.
		const ridge = 'xDimension="3" zDimension="2" height="0 1 0  0 1 0"';
		const sharp = await loadMesh(grid(`creaseAngle="1.5" ${ridge}`));
		for (const t of triangles(sharp.geometry))
			for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
		const smooth = await loadMesh(grid(`creaseAngle="1.6" ${ridge}`));
		for (const t of triangles(smooth.geometry)) {
			t.n.forEach((n, k) => {
				if (t.p[k][0] === 1) expectVector(n, [0, 1, 0]);
				else expect(dot(n, t.normal)).toBeCloseTo(1, 6);
			});
		}
	});

	it('colours per grid square (colorPerVertex FALSE) and per vertex', async () => {
		const colors = '<Color color="1 0 0  0 0 1  0.5 0.5 0.5  0 1 0  1 1 0  0 1 1"/>';
		const perQuad = await loadMesh(
			grid('colorPerVertex="false" xDimension="3" zDimension="2" height="0 0 0 0 0 0"', colors),
		);
		for (const t of triangles(perQuad.geometry)) {
			const expected = t.centroid[0] < 1 ? [1, 0, 0] : [0, 0, 1];
			for (const c of t.color) expect(c).toEqual(expected);
		}
		const perVertex = await loadMesh(
			grid('xDimension="3" zDimension="2" height="0 0 0 0 0 0"', colors),
		);
		const table = [
			[1, 0, 0],
			[0, 0, 1],
			[0.5, 0.5, 0.5].map(linear),
			[0, 1, 0],
			[1, 1, 0],
			[0, 1, 1],
		];
		for (const t of triangles(perVertex.geometry)) {
			t.color.forEach((c, k) => expectVector(c, table[t.p[k][0] + 3 * t.p[k][2]]));
		}
	});

	it('given normals per vertex and per grid square', async () => {
		const perQuad = await loadMesh(
			grid(
				'normalPerVertex="false" xDimension="3" zDimension="2" height="0 0 0 0 0 0"',
				'<Normal vector="0 1 0  0.6 0.8 0"/>',
			),
		);
		for (const t of triangles(perQuad.geometry)) {
			for (const n of t.n) expectVector(n, t.centroid[0] < 1 ? [0, 1, 0] : [0.6, 0.8, 0]);
		}
		const tooFew = await load(
			grid(
				'xDimension="3" zDimension="2" height="0 0 0 0 0 0"',
				'<Normal vector="0 1 0  0.6 0.8 0"/>',
			),
		);
		expect(messages(tooFew).join('\n')).toMatch(
			/field normal: 2 normals for 6 vertices; normals left out/,
		);
	});

	it('repairs a height count that does not match, with a warning', async () => {
		const { result, geometry } = await loadMesh(
			grid('xDimension="2" zDimension="2" height="1 1 1"'),
		);
		expect(messages(result)[0]).toMatch(
			/^test\.x3d:1:\d+: ElevationGrid .*field height: 3 heights for a 2 × 2 grid \(4\); the missing ones are 0/,
		);
		const heights = triangles(geometry).flatMap((t) => t.p.map((p) => `${p[0]},${p[2]}:${p[1]}`));
		expect(new Set(heights)).toEqual(new Set(['0,0:1', '1,0:1', '0,1:1', '1,1:0']));
		const extra = await load(grid('xDimension="2" zDimension="2" height="1 1 1 1 5"'));
		expect(messages(extra)[0]).toMatch(
			/5 heights for a 2 × 2 grid \(4\); the extra ones are ignored/,
		);
		expect(extra.stats.triangles).toBe(2);
	});
});
