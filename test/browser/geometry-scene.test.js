// A mixed X3D scene in a real browser: a lit Box, a concave IndexedFaceSet with
// a colour per face, and a PointSet, side by side. Each must appear where the
// camera projects it (computed here in float64) in the colour X3D's lighting
// gives it (computed here too), three.js writing linear colours out as sRGB.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/geometry.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const WIDTH = 320;
const HEIGHT = 160;
const CAMERA = { fov: 40, near: 0.1, far: 100, position: [0, 0, 10], lookAt: [0, 0, 0] };
const LIGHT = { direction: [-0.6, 0, -0.8], intensity: 0.9, color: [1, 1, 1] };
const BOX = { center: [-3, 0, 0], size: 1.5, diffuse: [0.8, 0.3, 0.2] };
const FACE_COLOR = [0.2, 0.6, 1];
const POINT_COLOR = [1, 0.9, 0.1];
const POINTS = [];
for (const dy of [-0.3, 0, 0.3]) for (const dx of [-0.3, 0, 0.3]) POINTS.push([3 + dx, dy, 0]);

const X3D = `<X3D version="4.0"><Scene>
<DirectionalLight direction="${LIGHT.direction.join(' ')}" intensity="${LIGHT.intensity}"/>
<Transform translation="${BOX.center.join(' ')}">
  <Shape><Appearance><Material diffuseColor="${BOX.diffuse.join(' ')}"/></Appearance><Box size="${BOX.size} ${BOX.size} ${BOX.size}"/></Shape>
</Transform>
<Shape><Appearance><Material/></Appearance>
  <IndexedFaceSet colorPerVertex="false" coordIndex="0 1 2 3 4 5 -1">
    <Coordinate point="-1 -1 0  1 -1 0  1 0 0  0 0 0  0 1 0  -1 1 0"/>
    <Color color="${FACE_COLOR.join(' ')}"/>
  </IndexedFaceSet>
</Shape>
<Shape><PointSet>
  <Coordinate point="${POINTS.map((p) => p.join(' ')).join('  ')}"/>
  <Color color="${POINTS.map(() => POINT_COLOR.join(' ')).join('  ')}"/>
</PointSet></Shape>
</Scene></X3D>`;

// ---- float64 expectations -------------------------------------------------

/** Window pixel (x right, y down, pixel centres at .5) of a world point seen by CAMERA. */
function project([x, y, z]) {
	const f = 1 / Math.tan((CAMERA.fov * Math.PI) / 360);
	const aspect = WIDTH / HEIGHT;
	const depth = CAMERA.position[2] - z; // the camera looks down −Z from (0, 0, 10)
	const ndcX = ((f / aspect) * (x - CAMERA.position[0])) / depth;
	const ndcY = (f * (y - CAMERA.position[1])) / depth;
	return [((ndcX + 1) / 2) * WIDTH, ((1 - ndcY) / 2) * HEIGHT];
}

const byte = (c) => Math.round(Math.min(1, Math.max(0, c)) * 255);

/**
 * X3D's lighting of a diffuse surface by one directional light, no ambient or
 * specular: I·max(N·L, 0)·diffuse, lit in sRGB as X3D browsers do (the loader's
 * default colour model), written out as they are.
 */
function litColor(diffuse, normal) {
	const d = LIGHT.direction;
	const length = Math.hypot(...d);
	const nDotL = Math.max(0, -(normal[0] * d[0] + normal[1] * d[1] + normal[2] * d[2]) / length);
	return diffuse.map((c) => byte(LIGHT.intensity * nDotL * c));
}

const near = (actual, expected, tolerance) =>
	expected.every((value, i) => Math.abs(actual[i] - value) <= tolerance);

describe('a Box, an IndexedFaceSet and a PointSet in one scene', () => {
	let image;
	let rendered;
	beforeAll(async () => {
		rendered = await harness.call('render', {
			x3d: X3D,
			width: WIDTH,
			height: HEIGHT,
			clearColor: [0, 0, 0],
			camera: CAMERA,
			light: LIGHT,
		});
		image = new Pixels(rendered.image);
	});

	it('draws the three shapes', () => {
		expect(rendered.drawn).toEqual(['Mesh:Box', 'Mesh:IndexedFaceSet', 'Points:PointSet']);
		expect(rendered.lights + (rendered.addedLight ? 1 : 0)).toBe(1);
		expect(harness.errors).toEqual([]);
	});

	it('draws the lit Box where its faces project, front and right side in their Phong colours', () => {
		const h = BOX.size / 2;
		const [cx, cy, cz] = BOX.center;
		const [left, top] = project([cx - h, cy + h, cz + h]);
		const [right, bottom] = project([cx + h, cy - h, cz + h]);
		const front = litColor(BOX.diffuse, [0, 0, 1]);
		let inside = 0;
		for (let y = Math.ceil(top + 1); y < bottom - 1; y++) {
			for (let x = Math.ceil(left + 1); x < right - 1; x++) {
				expect(near(image.at(x, y), front, 3), `(${x}, ${y}) ${image.at(x, y)} vs ${front}`).toBe(
					true,
				);
				inside++;
			}
		}
		expect(inside).toBeGreaterThan(600);
		// The right side (+X) shows between the front's right edge and the back's, lit at N·L = 0.6.
		const [backRight] = project([cx + h, cy, cz - h]);
		expect(backRight - right).toBeGreaterThan(3);
		const side = litColor(BOX.diffuse, [1, 0, 0]);
		const x = Math.floor((right + backRight) / 2);
		expect(near(image.at(x, Math.floor(project(BOX.center)[1])), side, 4)).toBe(true);
		// Nothing beyond the silhouette.
		expect(image.at(Math.floor(left) - 3, Math.floor((top + bottom) / 2))).toEqual([0, 0, 0, 255]);
		expect(image.at(Math.floor((left + right) / 2), Math.floor(top) - 3)).toEqual([0, 0, 0, 255]);
	});

	it('draws the L-shaped IndexedFaceSet in its face colour, lit, with its notch left empty', () => {
		const lit = litColor(FACE_COLOR, [0, 0, 1]);
		for (const [u, v] of [
			[-0.5, -0.5],
			[0.5, -0.5],
			[-0.5, 0.5],
			[-0.9, 0.9],
			[0.9, -0.9],
		]) {
			const [x, y] = project([u, v, 0]).map(Math.floor);
			expect(near(image.at(x, y), lit, 3), `(${u}, ${v}) → ${image.at(x, y)} vs ${lit}`).toBe(true);
		}
		for (const [u, v] of [
			[0.5, 0.5],
			[0.15, 0.85],
			[0.85, 0.15],
			[1.2, 0],
		]) {
			const [x, y] = project([u, v, 0]).map(Math.floor);
			expect(image.at(x, y), `(${u}, ${v}) is outside the L`).toEqual([0, 0, 0, 255]);
		}
	});

	it('draws each point of the PointSet at its pixel, unlit in its Color', () => {
		const color = POINT_COLOR.map(byte);
		for (const point of POINTS) {
			const [px, py] = project(point);
			const x = Math.floor(px);
			const y = Math.floor(py);
			let hit = false;
			for (let dy = -1; dy <= 1; dy++)
				for (let dx = -1; dx <= 1; dx++) if (near(image.at(x + dx, y + dy), color, 2)) hit = true;
			expect(hit, `point ${point} near pixel (${x}, ${y})`).toBe(true);
		}
		// 9 points of 1 px: no more than a few pixels each.
		const lit = image.count((rgba, x) => x > WIDTH * 0.6 && rgba[0] > 100);
		expect(lit).toBeGreaterThanOrEqual(9);
		expect(lit).toBeLessThanOrEqual(9 * 4);
	});
});
