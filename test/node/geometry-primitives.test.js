// Box, Sphere, Cylinder and Cone through the real loader, against 19775-1 13.3:
// sizes, parts left out, winding, normals and X3D's texture mapping.
import { describe, expect, it } from 'vitest';
import { DoubleSide, FrontSide } from 'three';
import { dot, drawables, length, load, loadMesh, messages, triangles } from './support/geometry.js';

const shape = (geometry) => `<Shape><Appearance><Material/></Appearance>${geometry}</Shape>`;

/** X3D's S around the Y axis: 0 at −Z, 0.25 at −X, 0.5 at +Z, 0.75 at +X. */
const sAround = ([x, , z]) => {
	const s = Math.atan2(-x, -z) / (2 * Math.PI);
	return s < 0 ? s + 1 : s;
};
/** Same S, allowing the seam's two values. */
const expectS = (s, expected) => {
	const d = Math.abs(s - expected);
	expect(Math.min(d, Math.abs(d - 1))).toBeLessThan(1e-5);
};

/** Every triangle's winding agrees with its vertex normals (front faces outward). */
function expectOutward(tris) {
	for (const t of tris) {
		if (t.area < 1e-9) continue;
		for (const n of t.n) expect(dot(n, t.normal)).toBeGreaterThan(0.2);
	}
}

describe('Box', () => {
	it('is size wide, 12 triangles facing out, one material', async () => {
		const { result, mesh, geometry } = await loadMesh(shape('<Box size="2 3 4"/>'));
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(12);
		expect(geometry.groups).toEqual([]);
		geometry.computeBoundingBox();
		expect(geometry.boundingBox.min.toArray()).toEqual([-1, -1.5, -2]);
		expect(geometry.boundingBox.max.toArray()).toEqual([1, 1.5, 2]);
		for (const t of tris) expect(dot(t.normal, t.centroid)).toBeGreaterThan(0);
		expectOutward(tris);
		expect(mesh.material.side).toBe(FrontSide);
	});

	it('maps the texture as X3D: sides upright from outside, top with −Z up, bottom with +Z up', async () => {
		const { geometry } = await loadMesh(shape('<Box size="2 2 2"/>'));
		// For each face: the vertex that must get (0, 0), the bottom-left of the upright image.
		const bottomLeft = {
			'+z': [-1, -1, 1],
			'-z': [1, -1, -1],
			'+x': [1, -1, 1],
			'-x': [-1, -1, -1],
			'+y': [-1, 1, 1], // seen from above, −Z up: bottom-left is −X, +Z
			'-y': [-1, -1, -1], // seen from below, +Z up: bottom-left is −X, −Z
		};
		const faceOf = (n) =>
			n[0] > 0.5
				? '+x'
				: n[0] < -0.5
					? '-x'
					: n[1] > 0.5
						? '+y'
						: n[1] < -0.5
							? '-y'
							: n[2] > 0.5
								? '+z'
								: '-z';
		let checked = 0;
		for (const t of triangles(geometry)) {
			t.p.forEach((p, k) => {
				const face = faceOf(t.n[k]);
				const corner = bottomLeft[face];
				const opposite = corner.map((c, i) => (Math.abs(t.n[k][i]) > 0.5 ? c : -c));
				if (p.every((v, i) => v === corner[i])) {
					expect(t.uv[k]).toEqual([0, 0]);
					checked++;
				}
				if (p.every((v, i) => v === opposite[i])) expect(t.uv[k]).toEqual([1, 1]);
			});
		}
		expect(checked).toBeGreaterThanOrEqual(6);
	});

	it('warns about a size that is not positive and draws nothing; solid FALSE draws both sides', async () => {
		const result = await load(shape('<Box size="1 0 1"/>'));
		expect(drawables(result)).toEqual([]);
		expect(messages(result)[0]).toMatch(/Box .*field size: size 1 0 1 is not positive; left out/);
		const { mesh } = await loadMesh(shape('<Box solid="false"/>'));
		expect(mesh.material.side).toBe(DoubleSide);
	});
});

describe('Sphere', () => {
	it('has X3D texture coordinates: S from the back (−Z) counterclockwise seen from above, T from the south pole', async () => {
		const { result, geometry } = await loadMesh(shape('<Sphere radius="2" subdivision="8 16"/>'));
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(16 * (2 * 8 - 2)); // 16 around, 8 bands, the pole bands single
		expectOutward(tris);
		let equator = 0;
		for (const t of tris) {
			t.p.forEach((p, k) => {
				expect(length(p)).toBeCloseTo(2, 5);
				const n = t.n[k];
				p.forEach((v, i) => expect(n[i]).toBeCloseTo(v / 2, 5));
				const [s, tt] = t.uv[k];
				expect(tt).toBeCloseTo(0.5 + Math.asin(p[1] / 2) / Math.PI, 5);
				if (Math.abs(p[1]) < 1.99) expectS(s, sAround(p));
				if (Math.abs(p[1]) < 1e-6) equator++;
			});
		}
		expect(equator).toBeGreaterThan(0);
		// The four compass points of the equator.
		const uvAt = (x, z) => {
			for (const t of tris)
				for (let k = 0; k < 3; k++) {
					const p = t.p[k];
					if (Math.abs(p[0] - x) < 1e-5 && Math.abs(p[1]) < 1e-5 && Math.abs(p[2] - z) < 1e-5)
						return t.uv[k];
				}
			return null;
		};
		expect(uvAt(-2, 0)[0]).toBeCloseTo(0.25, 5);
		expect(uvAt(0, 2)[0]).toBeCloseTo(0.5, 5);
		expect(uvAt(2, 0)[0]).toBeCloseTo(0.75, 5);
		expectS(uvAt(0, -2)[0], 0);
	});

	it('warns about a radius that is not positive', async () => {
		const result = await load(shape('<Sphere radius="-1"/>'));
		expect(drawables(result)).toEqual([]);
		expect(messages(result)[0]).toMatch(/field radius: radius -1 is not positive; left out/);
	});
});

describe('Cylinder', () => {
	it('leaves out the parts turned off', async () => {
		const side = triangles(
			(await loadMesh(shape('<Cylinder top="false" bottom="false"/>'))).geometry,
		);
		expect(side.length).toBe(64);
		for (const t of side) expect(Math.abs(t.normal[1])).toBeLessThan(1e-6);
		const top = triangles(
			(await loadMesh(shape('<Cylinder side="false" bottom="false" height="3"/>'))).geometry,
		);
		expect(top.length).toBe(32);
		for (const t of top) {
			expect(t.normal[1]).toBeCloseTo(1, 6);
			for (const p of t.p) expect(p[1]).toBeCloseTo(1.5, 6);
		}
		const bottom = triangles(
			(await loadMesh(shape('<Cylinder side="false" top="false"/>'))).geometry,
		);
		expect(bottom.length).toBe(32);
		for (const t of bottom) expect(t.normal[1]).toBeCloseTo(-1, 6);
		const none = await load(shape('<Cylinder side="false" top="false" bottom="false"/>'));
		expect(drawables(none)).toEqual([]);
		expect(none.warnings).toEqual([]);
	});

	it('faces out, with X3D texture coordinates on the side and the caps', async () => {
		const { result, geometry } = await loadMesh(
			shape('<Cylinder radius="2" height="4" subdivision="16"/>'),
		);
		expect(result.warnings).toEqual([]);
		const tris = triangles(geometry);
		expect(tris.length).toBe(16 * 4);
		expectOutward(tris);
		for (const t of tris) {
			t.p.forEach((p, k) => {
				const n = t.n[k];
				const [s, tt] = t.uv[k];
				if (Math.abs(n[1]) < 1e-6) {
					// Side: S around, T up.
					expectS(s, sAround(p));
					expect(tt).toBeCloseTo((p[1] + 2) / 4, 6);
					expect(n[0]).toBeCloseTo(p[0] / 2, 5);
				} else if (n[1] > 0) {
					// Top, upright with the top tilted to +Z: S along +X, T along −Z.
					expect(s).toBeCloseTo(0.5 + p[0] / 4, 5);
					expect(tt).toBeCloseTo(0.5 - p[2] / 4, 5);
				} else {
					// Bottom, upright with the top tilted to −Z: S along +X, T along +Z.
					expect(s).toBeCloseTo(0.5 + p[0] / 4, 5);
					expect(tt).toBeCloseTo(0.5 + p[2] / 4, 5);
				}
			});
		}
	});

	it('warns about a height that is not positive', async () => {
		const result = await load(shape('<Cylinder height="0"/>'));
		expect(drawables(result)).toEqual([]);
		expect(messages(result)[0]).toMatch(/field height: height 0 is not positive; left out/);
	});
});

describe('Cone', () => {
	it('has a side leaning by its slope and a bottom, each optional', async () => {
		const { geometry } = await loadMesh(shape('<Cone bottomRadius="1" height="2"/>'));
		const tris = triangles(geometry);
		expect(tris.length).toBe(64);
		expectOutward(tris);
		const slope = 1 / Math.hypot(1, 2); // normal's y: r / √(h² + r²)
		for (const t of tris) {
			for (const n of t.n) {
				if (n[1] < -0.99) continue; // bottom
				expect(n[1]).toBeCloseTo(slope, 5);
				expect(length(n)).toBeCloseTo(1, 5);
			}
		}
		const apex = tris.flatMap((t) => t.p).filter((p) => p[1] > 0.99);
		for (const p of apex) expect(p).toEqual([0, 1, 0]);
		const bottom = triangles((await loadMesh(shape('<Cone side="false"/>'))).geometry);
		expect(bottom.length).toBe(32);
		for (const t of bottom) expect(t.normal[1]).toBeCloseTo(-1, 6);
		const side = triangles((await loadMesh(shape('<Cone bottom="false"/>'))).geometry);
		expect(side.length).toBe(32);
		const none = await load(shape('<Cone side="false" bottom="false"/>'));
		expect(drawables(none)).toEqual([]);
	});

	it('maps the side from the back counterclockwise, the bottom upright with the top tilted to −Z', async () => {
		const { geometry } = await loadMesh(shape('<Cone bottomRadius="2" height="2"/>'));
		for (const t of triangles(geometry)) {
			t.p.forEach((p, k) => {
				const [s, tt] = t.uv[k];
				if (t.n[k][1] < -0.99) {
					expect(s).toBeCloseTo(0.5 + p[0] / 4, 5);
					expect(tt).toBeCloseTo(0.5 + p[2] / 4, 5);
				} else if (p[1] < 0) {
					expectS(s, sAround(p));
					expect(tt).toBe(0);
				} else {
					expect(tt).toBe(1);
				}
			});
		}
	});

	it('warns about a bottomRadius that is not positive', async () => {
		const result = await load(shape('<Cone bottomRadius="0"/>'));
		expect(drawables(result)).toEqual([]);
		expect(messages(result)[0]).toMatch(
			/field bottomRadius: bottomRadius 0 is not positive; left out/,
		);
	});
});
