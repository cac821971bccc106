// IndexedFaceSet through the real loader, against 19775-1 13.3.6: polygons,
// triangulation, winding, crease angles, per-face and per-vertex attributes,
// default texture coordinates, and what happens to bad indices.
import { describe, expect, it } from 'vitest';
import { DoubleSide, FrontSide } from 'three';
import {
	dot,
	insidePolygon,
	length,
	linear,
	load,
	loadMesh,
	messages,
	triangles,
} from './support/geometry.js';

const expectVector = (actual, expected, digits = 6) =>
	expected.forEach((value, i) => expect(actual[i]).toBeCloseTo(value, digits));

const ifs = (attributes, children) =>
	`<Shape><Appearance><Material/></Appearance><IndexedFaceSet ${attributes}>${children}</IndexedFaceSet></Shape>`;

const CUBE_POINTS = '-1 -1 1  1 -1 1  1 1 1  -1 1 1  -1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1';
// Six quads, counterclockwise seen from outside.
const CUBE_INDEX = '0 1 2 3 -1 5 4 7 6 -1 1 5 6 2 -1 4 0 3 7 -1 3 2 6 7 -1 4 5 1 0 -1';

/** An n-sided prism's side (a cylinder-like strip), radius 1, y from 0 to 1. */
function prism(n, { caps = false } = {}) {
	const points = [];
	for (let k = 0; k < n; k++) {
		const a = (2 * Math.PI * k) / n;
		points.push(`${Math.cos(a)} 0 ${-Math.sin(a)}`, `${Math.cos(a)} 1 ${-Math.sin(a)}`);
	}
	const faces = [];
	for (let k = 0; k < n; k++) {
		const b0 = 2 * k;
		const b1 = 2 * ((k + 1) % n);
		// Counterclockwise seen from outside (the angle grows counterclockwise seen from above).
		faces.push(`${b0} ${b1} ${b1 + 1} ${b0 + 1}`);
	}
	if (caps) {
		faces.push(
			Array.from({ length: n }, (_, k) => 2 * k + 1).join(' '),
			Array.from({ length: n }, (_, k) => 2 * (n - 1 - k)).join(' '),
		);
	}
	return { points: points.join('  '), index: faces.join(' -1 ') };
}

describe('IndexedFaceSet: polygons and triangles', () => {
	it('splits coordIndex at -1, counts a last polygon without -1, fans convex polygons', async () => {
		const { result, geometry } = await loadMesh(
			ifs(
				'coordIndex="0 1 2 3 -1 1 0 4 -1 5 6 7 8 9"',
				'<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0  0.5 -1 0  3 0 0  4 0 0  4.5 1 0  3.5 2 0  2.5 1 0"/>',
			),
		);
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(2 + 1 + 3);
		expect(result.stats.triangles).toBe(6);
		// Every triangle faces +Z (counterclockwise in the xy plane) and the areas add up.
		for (const t of tris) expect(t.normal[2]).toBeCloseTo(1, 6);
		const area = tris.reduce((sum, t) => sum + t.area, 0);
		expect(area).toBeCloseTo(1 + 0.5 + 2.5, 5);
	});

	it('triangulates a concave L-shaped polygon inside its outline, declared convex or not', async () => {
		const outline = [
			[0, 0],
			[2, 0],
			[2, 1],
			[1, 1],
			[1, 2],
			[0, 2],
		];
		// In a tilted plane: (u, v) → (u, 0.3·u + 0.2·v, v), so the projection has to be found.
		const to3D = ([u, v]) => [u, 0.3 * u + 0.2 * v, v];
		const points = outline.map((p) => to3D(p).join(' ')).join('  ');
		for (const convex of ['true', 'false']) {
			// Reversed order: counterclockwise seen from +Y after the tilt.
			const { result, geometry } = await loadMesh(
				ifs(`convex="${convex}" coordIndex="5 4 3 2 1 0"`, `<Coordinate point="${points}"/>`),
			);
			expect(result.warnings).toEqual([]);
			const tris = triangles(geometry);
			expect(tris.length).toBe(4);
			let area = 0;
			for (const t of tris) {
				const [u, , v] = t.centroid;
				expect(insidePolygon([u, v], outline)).toBe(true);
				expect(t.normal[1]).toBeGreaterThan(0); // all with the polygon's winding
				area += t.area;
			}
			// The L has area 3 in (u, v); the tilt stretches it by |(−0.3, 1, −0.2)|.
			expect(area).toBeCloseTo(3 * Math.hypot(0.3, 1, 0.2), 5);
		}
	});

	it('cuts a star (every turn the same way, yet not convex) by Earcut', async () => {
		const points = [];
		for (let k = 0; k < 10; k++) {
			const r = k % 2 ? 0.4 : 1;
			const a = (Math.PI * 2 * k) / 10;
			points.push([r * Math.cos(a), r * Math.sin(a)]);
		}
		const { geometry } = await loadMesh(
			ifs(
				'coordIndex="0 1 2 3 4 5 6 7 8 9"',
				`<Coordinate point="${points.map((p) => `${p[0]} ${p[1]} 0`).join('  ')}"/>`,
			),
		);
		const tris = triangles(geometry);
		expect(tris.length).toBe(8);
		for (const t of tris) expect(insidePolygon(t.centroid, points)).toBe(true);
	});

	it('flips the winding and the generated normals when ccw is FALSE; solid FALSE draws both sides', async () => {
		const square = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/>';
		const front = await loadMesh(ifs('coordIndex="0 1 2 3"', square));
		for (const t of triangles(front.geometry)) {
			expect(t.normal[2]).toBeCloseTo(1, 6);
			for (const n of t.n) expectVector(n, [0, 0, 1]);
		}
		expect(front.mesh.material.side).toBe(FrontSide);
		const back = await loadMesh(ifs('ccw="false" solid="false" coordIndex="0 1 2 3"', square));
		for (const t of triangles(back.geometry)) {
			expect(t.normal[2]).toBeCloseTo(-1, 6);
			for (const n of t.n) expectVector(n, [0, 0, -1]);
		}
		expect(back.mesh.material.side).toBe(DoubleSide);
	});
});

describe('IndexedFaceSet: normals', () => {
	it('creaseAngle on a cube: faceted below 90°, one normal per corner (along the diagonal) above', async () => {
		const flat = await loadMesh(
			ifs(`creaseAngle="1.5" coordIndex="${CUBE_INDEX}"`, `<Coordinate point="${CUBE_POINTS}"/>`),
		);
		expect(flat.geometry.attributes.position.count).toBe(24);
		for (const t of triangles(flat.geometry)) {
			for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
		}
		const smooth = await loadMesh(
			ifs(`creaseAngle="1.6" coordIndex="${CUBE_INDEX}"`, `<Coordinate point="${CUBE_POINTS}"/>`),
		);
		expect(smooth.geometry.attributes.position.count).toBe(8);
		for (const t of triangles(smooth.geometry)) {
			t.n.forEach((n, k) => {
				const p = t.p[k];
				expect(dot(n, p) / length(p)).toBeCloseTo(1, 6);
			});
		}
	});

	it('generates one normal per face when normalPerVertex is FALSE, whatever the crease angle', async () => {
		const { geometry } = await loadMesh(
			ifs(
				`normalPerVertex="false" creaseAngle="3.14" coordIndex="${CUBE_INDEX}"`,
				`<Coordinate point="${CUBE_POINTS}"/>`,
			),
		);
		for (const t of triangles(geometry)) {
			for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
		}
	});

	it('creaseAngle on an octagonal prism: smooth sides above 45°, faceted below, caps kept sharp', async () => {
		const { points, index } = prism(8, { caps: true });
		const smooth = await loadMesh(
			ifs(`creaseAngle="0.8" coordIndex="${index}"`, `<Coordinate point="${points}"/>`),
		);
		for (const t of triangles(smooth.geometry)) {
			const isCap = Math.abs(t.normal[1]) > 0.99;
			t.n.forEach((n, k) => {
				if (isCap) {
					expect(n[1]).toBeCloseTo(Math.sign(t.normal[1]), 6);
				} else {
					// Radial at the vertex: (x, 0, z) of the point.
					const [x, , z] = t.p[k];
					expect(n[1]).toBeCloseTo(0, 6);
					expect(n[0]).toBeCloseTo(x, 5);
					expect(n[2]).toBeCloseTo(z, 5);
				}
			});
		}
		const flat = await loadMesh(
			ifs(`creaseAngle="0.7" coordIndex="${index}"`, `<Coordinate point="${points}"/>`),
		);
		for (const t of triangles(flat.geometry)) {
			for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
		}
		// Default creaseAngle 0: faceted.
		const none = await loadMesh(ifs(`coordIndex="${index}"`, `<Coordinate point="${points}"/>`));
		for (const t of triangles(none.geometry)) {
			for (const n of t.n) expect(dot(n, t.normal)).toBeCloseTo(1, 6);
		}
	});

	it('uses given normals per vertex (normalIndex, or coordIndex when empty) and per face', async () => {
		const coords = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0  2 0 0  2 1 0"/>';
		const normals = '<Normal vector="1 0 0  0 1 0  0 0 1  0.6 0.8 0  0 0.6 0.8  0.8 0 0.6"/>';
		const byCoord = await loadMesh(ifs('coordIndex="0 1 2 3 -1 1 4 5 2"', coords + normals));
		const table = [
			[1, 0, 0],
			[0, 1, 0],
			[0, 0, 1],
			[0.6, 0.8, 0],
			[0, 0.6, 0.8],
			[0.8, 0, 0.6],
		];
		const position = (p) => Math.round(p[0]) + Math.round(p[1]) * 3; // coordinate id of the grid above
		const coordOf = { 0: 0, 1: 1, 4: 2, 3: 3, 2: 4, 5: 5 };
		for (const t of triangles(byCoord.geometry)) {
			t.n.forEach((n, k) => {
				const id = coordOf[position(t.p[k])];
				table[id].forEach((value, i) => expect(n[i]).toBeCloseTo(value, 6));
			});
		}
		const byIndex = await loadMesh(
			ifs('coordIndex="0 1 2 3 -1 1 4 5 2" normalIndex="5 5 5 5 -1 4 4 4 4"', coords + normals),
		);
		const tris = triangles(byIndex.geometry);
		for (const t of tris) {
			const expected = t.centroid[0] < 1 ? table[5] : table[4];
			for (const n of t.n) expected.forEach((value, i) => expect(n[i]).toBeCloseTo(value, 6));
		}
		const perFace = await loadMesh(
			ifs(
				'normalPerVertex="false" coordIndex="0 1 2 3 -1 1 4 5 2" normalIndex="3 1"',
				coords + normals,
			),
		);
		for (const t of triangles(perFace.geometry)) {
			const expected = t.centroid[0] < 1 ? table[3] : table[1];
			for (const n of t.n) expected.forEach((value, i) => expect(n[i]).toBeCloseTo(value, 6));
		}
		// Per face without normalIndex: in face order.
		const faceOrder = await loadMesh(
			ifs('normalPerVertex="false" coordIndex="0 1 2 3 -1 1 4 5 2"', coords + normals),
		);
		for (const t of triangles(faceOrder.geometry)) {
			const expected = t.centroid[0] < 1 ? table[0] : table[1];
			for (const n of t.n) expected.forEach((value, i) => expect(n[i]).toBeCloseTo(value, 6));
		}
	});
});

describe('IndexedFaceSet: colours and texture coordinates', () => {
	const coords = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0  2 0 0  2 1 0"/>';
	const color = '<Color color="1 0 0  0 1 0  0 0 1  0.5 0.5 0.5  1 1 0  0 1 1"/>';
	const lin = (rgb) => rgb.map(linear);

	it('colours per face: colorIndex per face, or face order', async () => {
		const ordered = await loadMesh(
			ifs('colorPerVertex="false" coordIndex="0 1 2 3 -1 1 4 5 2"', coords + color),
		);
		expect(ordered.mesh.material.vertexColors).toBe(true);
		for (const t of triangles(ordered.geometry)) {
			const expected = t.centroid[0] < 1 ? [1, 0, 0] : [0, 1, 0];
			for (const c of t.color) expect(c).toEqual(expected);
		}
		const indexed = await loadMesh(
			ifs(
				'colorPerVertex="false" colorIndex="3 2" coordIndex="0 1 2 3 -1 1 4 5 2"',
				coords + color,
			),
		);
		for (const t of triangles(indexed.geometry)) {
			const expected = t.centroid[0] < 1 ? lin([0.5, 0.5, 0.5]) : [0, 0, 1];
			for (const c of t.color) expected.forEach((v, i) => expect(c[i]).toBeCloseTo(v, 6));
		}
	});

	it('colours per vertex: colorIndex per corner, or coordIndex', async () => {
		const byIndex = await loadMesh(
			ifs('colorIndex="3 3 3 3 -1 0 1 1 0" coordIndex="0 1 2 3 -1 1 4 5 2"', coords + color),
		);
		// The shared edge 1–2 has two colours: grey in the left quad, red/green in the right one.
		for (const t of triangles(byIndex.geometry)) {
			t.color.forEach((c, k) => {
				const [x] = t.p[k];
				const expected = t.centroid[0] < 1 ? lin([0.5, 0.5, 0.5]) : x < 1.5 ? [1, 0, 0] : [0, 1, 0];
				expected.forEach((v, i) => expect(c[i]).toBeCloseTo(v, 6));
			});
		}
		const byCoord = await loadMesh(ifs('coordIndex="0 1 2 3 -1 1 4 5 2"', coords + color));
		const colorAt = {
			'0,0': [1, 0, 0],
			'1,0': [0, 1, 0],
			'1,1': [0, 0, 1],
			'0,1': lin([0.5, 0.5, 0.5]),
			'2,0': [1, 1, 0],
			'2,1': [0, 1, 1],
		};
		for (const t of triangles(byCoord.geometry)) {
			t.color.forEach((c, k) => {
				const expected = colorAt[`${t.p[k][0]},${t.p[k][1]}`];
				expected.forEach((v, i) => expect(c[i]).toBeCloseTo(v, 6));
			});
		}
	});

	it('ColorRGBA gives four components and a transparent material', async () => {
		const { mesh, geometry } = await loadMesh(
			ifs(
				'coordIndex="0 1 2"',
				'<Coordinate point="0 0 0  1 0 0  0 1 0"/><ColorRGBA color="1 0 0 0.5  0 1 0 1  0 0 1 0.25"/>',
			),
		);
		expect(geometry.attributes.color.itemSize).toBe(4);
		expect(mesh.material.transparent).toBe(true);
		const alphas = triangles(geometry)[0]
			.color.map((c) => c[3])
			.sort();
		expect(alphas).toEqual([0.25, 0.5, 1]);
	});

	it('default texture coordinates: S along the longest side, T along the next, in S units', async () => {
		// x spans 4, y spans 2: S = (x + 2) / 4, T = (y + 1) / 4.
		const { geometry } = await loadMesh(
			ifs('coordIndex="0 1 2 3"', '<Coordinate point="-2 -1 0  2 -1 0  2 1 0  -2 1 0"/>'),
		);
		for (const t of triangles(geometry)) {
			t.uv.forEach((uv, k) => {
				expect(uv[0]).toBeCloseTo((t.p[k][0] + 2) / 4, 6);
				expect(uv[1]).toBeCloseTo((t.p[k][1] + 1) / 4, 6);
			});
		}
		// z longest, then x (y flat): S from z, T from x.
		const zx = await loadMesh(
			ifs('coordIndex="0 1 2 3"', '<Coordinate point="0 5 0  1 5 0  1 5 -3  0 5 -3"/>'),
		);
		for (const t of triangles(zx.geometry)) {
			t.uv.forEach((uv, k) => {
				expect(uv[0]).toBeCloseTo((t.p[k][2] + 3) / 3, 6);
				expect(uv[1]).toBeCloseTo(t.p[k][0] / 3, 6);
			});
		}
	});

	it('texture coordinates by texCoordIndex, or by coordIndex when empty', async () => {
		const tex = '<TextureCoordinate point="0 0  1 0  1 1  0 1"/>';
		const square = '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/>';
		const byCoord = await loadMesh(ifs('coordIndex="0 1 2 3"', square + tex));
		for (const t of triangles(byCoord.geometry)) {
			t.uv.forEach((uv, k) => expect(uv).toEqual([t.p[k][0], t.p[k][1]]));
		}
		const rotated = await loadMesh(
			ifs('coordIndex="0 1 2 3" texCoordIndex="1 2 3 0"', square + tex),
		);
		for (const t of triangles(rotated.geometry)) {
			// (x, y) → (1 − y, x)… coordinate 0 (0, 0) takes (1, 0); 1 (1, 0) takes (1, 1).
			t.uv.forEach((uv, k) => expect(uv).toEqual([1 - t.p[k][1], t.p[k][0]]));
		}
	});
});

describe('IndexedFaceSet: problems', () => {
	it('leaves out a polygon with an index out of range, with a warning naming field, index, limit and line', async () => {
		const result = await load(`
<Shape>
  <IndexedFaceSet coordIndex="0 1 2 -1 0 2 9 -1 0 2 3">
    <Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/>
  </IndexedFaceSet>
</Shape>`);
		const [message, ...rest] = messages(result);
		expect(rest).toEqual([]);
		expect(message).toMatch(/^test\.x3d:3:3: IndexedFaceSet .*field coordIndex: /);
		expect(message).toMatch(/index 9 at position 6 is out of range \(4 coordinates\)/);
		expect(message).toMatch(/1 polygon with bad indices left out, 2 kept/);
		expect(result.stats.triangles).toBe(2);
	});

	it('checks colorIndex, normalIndex and texCoordIndex too, and too few colours by coordIndex', async () => {
		const result = await load(
			ifs(
				'colorIndex="0 0 0 -1 0 0 7" normalIndex="0 0 0 -1 0 0" texCoordIndex="0 0 0 -1 0 0 0 -1 0 0 5" coordIndex="0 1 2 -1 0 2 3 -1 1 2 3"',
				'<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/><Color color="1 0 0"/><Normal vector="0 0 1"/><TextureCoordinate point="0 0"/>',
			),
		);
		const text = messages(result).join('\n');
		expect(text).toMatch(/field colorIndex: index 7 at position 6 is out of range \(1 colours\)/);
		expect(text).toMatch(/field normalIndex: no index at position 6 \(the field has 6\)/);
		expect(text).toMatch(
			/field texCoordIndex: index 5 at position 10 is out of range \(1 texture coordinates\)/,
		);
		expect(result.stats.triangles).toBe(1);
		const short = await load(
			ifs(
				'coordIndex="0 1 2 -1 0 2 3"',
				'<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/><Color color="1 0 0  0 1 0  0 0 1"/>',
			),
		);
		expect(messages(short).join('\n')).toMatch(
			/field color: 3 colours for coordIndex 3 at position 6/,
		);
		expect(short.stats.triangles).toBe(1);
	});

	it('skips polygons of fewer than 3 vertices with a warning', async () => {
		const result = await load(
			ifs('coordIndex="0 1 -1 0 1 2 -1 3 -1"', '<Coordinate point="0 0 0  1 0 0  1 1 0  0 1 0"/>'),
		);
		const text = messages(result).join('\n');
		expect(text).toMatch(
			/field coordIndex: 2 polygons of fewer than 3 vertices skipped \(the first at position 0\)/,
		);
		expect(result.stats.triangles).toBe(1);
	});

	it('reads no NaN coordinates: the field is invalid and its default (no points) is used', async () => {
		const result = await load(
			ifs('coordIndex="0 1 2"', '<Coordinate point="0 0 0  1 0 0  NaN 1 0"/>'),
		);
		expect(messages(result).join('\n')).toMatch(
			/Coordinate .* field point: 'NaN' is not a finite single-precision number; the default \(empty\) is used/,
		);
		expect(result.stats.triangles).toBe(0);
	});

	it('keeps CoordinateDouble precise: points relative to their centre, the centre in the transform', async () => {
		const { mesh, geometry } = await loadMesh(
			ifs(
				'coordIndex="0 1 2"',
				'<CoordinateDouble point="1000000.5 2000000 0  1000001.5 2000000 0  1000000.5 2000001 0"/>',
			),
		);
		expect(mesh.position.x).toBeCloseTo(1000001, 6);
		expect(mesh.position.y).toBeCloseTo(2000000.5, 6);
		const [t] = triangles(geometry);
		expect(t.p[0]).toEqual([-0.5, -0.5, 0]);
	});
});

describe('IndexedFaceSet: size', () => {
	// Its speed is measured by packages/x3d-loader/bench/geometry-bench.js, not asserted here.
	it('builds 100 000 smoothed quads with every triangle', async () => {
		const n = 317; // 316 × 316 = 99 856 quads
		const points = new Array(n * n);
		for (let j = 0; j < n; j++)
			for (let i = 0; i < n; i++)
				points[i + j * n] = `${i} ${Math.sin(i * 0.1) * Math.cos(j * 0.1)} ${j}`;
		const index = [];
		for (let j = 0; j < n - 1; j++)
			for (let i = 0; i < n - 1; i++) {
				const v = i + j * n;
				index.push(`${v} ${v + n} ${v + n + 1} ${v + 1} -1`);
			}
		const result = await load(
			ifs(
				`creaseAngle="0.5" coordIndex="${index.join(' ')}"`,
				`<Coordinate point="${points.join(' ')}"/>`,
			),
		);
		expect(result.warnings).toEqual([]);
		expect(result.stats.triangles).toBe(2 * 316 * 316);
	});
});
