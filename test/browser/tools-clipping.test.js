// Clipping shared by points and meshes: a box far from the origin (world
// coordinates, float64) with edges 0.01 from points keeps exactly the points
// inside ('inside') or outside ('outside'), clips the mesh behind them the same
// way, and clipped points are not picked.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { keptByClipping } from '@pointprops/pointprops-material/reference';
import { boxPlanes } from '@pointprops/pointprops-material';
import { Box3, Vector3 } from 'three';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/tools.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const ORIGIN = [6.26e6, 849216.25, 463.5];
const CELL = 8;
const N = 10; // a 10 × 10 grid of points 8 units apart, centred on pixels (8i + 4, 8j + 4)
const points = [];
for (let j = 0; j < N; j++)
	for (let i = 0; i < N; i++) points.push([i * CELL + 4, -(j * CELL + 4), 0]);
// World box: x from point column 2 to 6, y rows 1 to 4, edges 0.01 outside those
// points; deep enough in z to hold the wall.
const BOX = {
	min: [ORIGIN[0] + 2 * CELL + 4 - 0.01, ORIGIN[1] - (4 * CELL + 4) - 0.01, ORIGIN[2] - 10],
	max: [ORIGIN[0] + 6 * CELL + 4 + 0.01, ORIGIN[1] - (1 * CELL + 4) + 0.01, ORIGIN[2] + 10],
};
const SIZE = N * CELL;

function description(mode) {
	return {
		width: SIZE,
		height: SIZE,
		camera: {
			type: 'orthographic',
			left: 0,
			right: SIZE,
			top: 0,
			bottom: -SIZE,
			near: -10,
			far: 10,
			position: ORIGIN,
		},
		clouds: [
			{
				name: 'cloud',
				positions: points.flat(),
				origin: ORIGIN,
				material: {
					pointSizeScaleFactor: 4,
					pointSizeMinValue: 4,
					pointSizeMaxValue: 4,
					emissive: 0xffffff,
				},
			},
		],
		// A blue plane behind the points, filling the view.
		meshes: [
			{
				name: 'wall',
				width: SIZE,
				height: SIZE,
				position: [ORIGIN[0] + SIZE / 2, ORIGIN[1] - SIZE / 2, ORIGIN[2] - 5],
				color: 0x0000ff,
			},
		],
		clipping: { mode, boxes: [BOX] },
	};
}

const planes = boxPlanes(new Box3(new Vector3(...BOX.min), new Vector3(...BOX.max))).map((p) => ({
	normal: p.normal.toArray(),
	constant: p.constant,
}));

describe('a clipping box 6.26·10⁶ units from the origin', () => {
	for (const mode of ['inside', 'outside']) {
		it(`${mode}: points and the mesh are clipped as the float64 reference says`, async () => {
			const { image } = await harness.call('render', description(mode));
			expect(harness.errors).toEqual([]);
			const pixels = new Pixels(image);
			let kept = 0;
			points.forEach(([x, y], k) => {
				const world = [ORIGIN[0] + x, ORIGIN[1] + y, ORIGIN[2]];
				const expected = keptByClipping(world, planes, mode);
				if (expected) kept++;
				const [r, g, b] = pixels.at(x, -y);
				expect(r === 255 && g === 255 && b === 255, `point ${k} (${mode})`).toBe(expected);
				// The wall between points (the centre of the pixel 3 px right of a point
				// centre's pixel) follows the same box, away from its edges.
				const wall = [ORIGIN[0] + x + 3.5, ORIGIN[1] + y - 0.5, ORIGIN[2] - 5];
				const nearEdge = [0, 1].some(
					(c) => Math.min(Math.abs(wall[c] - BOX.min[c]), Math.abs(wall[c] - BOX.max[c])) < 1,
				);
				if (!nearEdge)
					expect(pixels.at(x + 3, -y)[2] === 255, `wall right of ${k}`).toBe(
						keptByClipping(wall, planes, mode),
					);
			});
			expect(kept).toBe(mode === 'inside' ? 5 * 4 : 100 - 20);
		});
	}

	it('clipped points are not picked; the clipped mesh behind is not either', async () => {
		const inside = description('inside');
		inside.pickRadius = 0;
		// Point (0, 0) is outside the box: nothing there. Point (3, 2) is inside.
		const hits = await harness.call('pick', inside, [
			[4, 4],
			[3 * CELL + 4, 2 * CELL + 4],
			[3 * CELL + 6, 2 * CELL + 4],
		]);
		expect(hits[0]).toBeNull();
		expect(hits[1]).toMatchObject({ kind: 'point', name: 'cloud', index: 2 * N + 3 });
		expect(hits[2]).toMatchObject({ kind: 'mesh', name: 'wall' });
		const outside = description('outside');
		outside.pickRadius = 0;
		const [inBox, outOfBox] = await harness.call('pick', outside, [
			[3 * CELL + 4, 2 * CELL + 4],
			[4, 4],
		]);
		expect(inBox).toBeNull();
		expect(outOfBox).toMatchObject({ kind: 'point', index: 0 });
	});
});
