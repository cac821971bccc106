// LOD: every level built (in Node, with no camera, too), one shown, chosen from
// the viewer's distance to center in the LOD's local coordinates by X3D's ranges.
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera } from 'three';
import { X3DLoader, X3DLOD } from '@pointprops/x3d-loader';

const point = (x) => `<Shape><PointSet><Coordinate point='${x} 0 0'/></PointSet></Shape>`;

async function loadLOD(lod, around = (inner) => inner) {
	const text = `<X3D><Scene>${around(lod)}</Scene></X3D>`;
	const result = await new X3DLoader().parse(text, '', 'lod.x3d');
	let found = null;
	result.scene.traverse((o) => (found ??= o.isX3DLOD ? o : null));
	result.scene.updateMatrixWorld(true);
	return { result, lod: found };
}

/** The level shown with the camera at `position` (world). */
function levelAt(lod, position) {
	const camera = new PerspectiveCamera();
	camera.position.fromArray(position);
	camera.updateMatrixWorld(true);
	lod.update(camera);
	const shown = lod.levels.filter((level) => level.object.visible);
	expect(shown.length).toBe(1);
	return lod.levels.indexOf(shown[0]);
}

describe('LOD', () => {
	it('builds every level and shows level 0 before any frame', async () => {
		const { lod, result } = await loadLOD(
			`<LOD range='10 20'>${point(0)}${point(1)}<Group>${point(2)}</Group></LOD>`,
		);
		expect(lod).toBeInstanceOf(X3DLOD);
		expect(lod.levels.length).toBe(3);
		expect(lod.levels.map((l) => l.object.visible)).toEqual([true, false, false]);
		expect(result.stats.points).toBe(3);
		expect(result.warnings).toEqual([]);
	});

	it('picks level i for range[i−1] ≤ d < range[i], measured from center', async () => {
		const { lod } = await loadLOD(
			`<LOD center='5 0 0' range='10 20'>${point(0)}${point(1)}${point(2)}</LOD>`,
		);
		expect(levelAt(lod, [5, 0, 9.99])).toBe(0);
		expect(levelAt(lod, [5, 0, 10])).toBe(1); // a range is the first distance of the next level
		expect(levelAt(lod, [5, 19.99, 0])).toBe(1);
		expect(levelAt(lod, [5, 0, 20])).toBe(2);
		expect(levelAt(lod, [5, 0, 1e6])).toBe(2);
		// The distance is to center (5 0 0), not to the origin: (−4, 0, 0) is 9 away.
		expect(levelAt(lod, [-4, 0, 0])).toBe(0);
		expect(levelAt(lod, [-6, 0, 0])).toBe(1);
	});

	it('measures in local coordinates, scaling included (X3D 23.4.3)', async () => {
		const { lod } = await loadLOD(
			`<LOD range='10'>${point(0)}${point(1)}</LOD>`,
			(inner) => `<Transform translation='100 0 0' scale='2 2 2'>${inner}</Transform>`,
		);
		// 15 world units away = 7.5 local units: still level 0; 21 world = 10.5 local: level 1.
		expect(levelAt(lod, [115, 0, 0])).toBe(0);
		expect(levelAt(lod, [121, 0, 0])).toBe(1);
	});

	it('repeats the last child past its ranges and never shows children past range.length + 1', async () => {
		const few = await loadLOD(`<LOD range='1 2 3'>${point(0)}${point(1)}</LOD>`);
		expect(levelAt(few.lod, [0, 0, 0.5])).toBe(0);
		expect(levelAt(few.lod, [0, 0, 2.5])).toBe(1);
		expect(levelAt(few.lod, [0, 0, 50])).toBe(1);
		const many = await loadLOD(`<LOD range='1'>${point(0)}${point(1)}${point(2)}</LOD>`);
		expect(levelAt(many.lod, [0, 0, 50])).toBe(1);
		expect(many.result.warnings.map((w) => w.message)).toEqual([
			'3 levels for 1 ranges: levels past 2 are never shown',
		]);
	});

	it('shows level 0 for an empty range, and reads X3D 3’s level field', async () => {
		const { lod } = await loadLOD(
			`<LOD><Group containerField='level'>${point(0)}</Group>${point(1)}</LOD>`,
		);
		expect(lod.levels.length).toBe(2);
		expect(levelAt(lod, [0, 0, 1e6])).toBe(0);
	});

	it('forceTransitions steps through every level, one per frame', async () => {
		const { lod } = await loadLOD(
			`<LOD range='1 2 3' forceTransitions='true'>${point(0)}${point(1)}${point(2)}${point(3)}</LOD>`,
		);
		expect([0, 1, 2, 3, 3].map(() => levelAt(lod, [0, 0, 100]))).toEqual([1, 2, 3, 3, 3]);
		expect(levelAt(lod, [0, 0, 0])).toBe(2);
		const free = await loadLOD(
			`<LOD range='1 2 3'>${point(0)}${point(1)}${point(2)}${point(3)}</LOD>`,
		);
		expect(levelAt(free.lod, [0, 0, 100])).toBe(3);
	});

	it('sorts a range that is not increasing, with a warning', async () => {
		const { lod, result } = await loadLOD(
			`<LOD range='20 10'>${point(0)}${point(1)}${point(2)}</LOD>`,
		);
		expect(lod.ranges).toEqual([10, 20]);
		expect(result.warnings[0].message).toMatch(/range 20 10 is not increasing/);
		expect(result.warnings[0].field).toBe('range');
	});

	it('a USE is an X3DLOD with the same levels, chosen on its own', async () => {
		const { result } = await loadLOD(
			`<Transform><LOD DEF='L' range='10'>${point(0)}${point(1)}</LOD></Transform><Transform translation='100 0 0'><LOD USE='L'/></Transform>`,
		);
		const lods = [];
		result.scene.traverse((o) => o.isX3DLOD && lods.push(o));
		expect(lods.length).toBe(2);
		expect(lods[1].ranges).toEqual([10]);
		expect(lods[1].levels.length).toBe(2);
		expect(levelAt(lods[0], [0, 0, 5])).toBe(0);
		expect(levelAt(lods[1], [0, 0, 5])).toBe(1);
		expect(lods[1].levels[0].object.geometry).toBe(lods[0].levels[0].object.geometry);
	});
});
