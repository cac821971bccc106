// Eye-dome lighting read back from the canvas: a layer of points behind a nearer
// one darkens along the edge exactly as the formula says (float64), the nearer
// side and flat areas stay as drawn, a nearer mesh is never drawn over, and
// sphere-depth splats get shaded as balls.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { encodeSRGB8 } from '@pointprops/pointprops-material/reference';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/tools.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const SIZE = 64;
const STRENGTH = 0.004;

/** Points every 4 px (4 px squares, abutting) over [x0, x1) × [y0, y1) px at eye depth `depth`. */
function layer([x0, x1], [y0, y1], depth) {
	const positions = [];
	for (let y = y0; y < y1; y += 4)
		for (let x = x0; x < x1; x += 4) positions.push(x + 2, -(y + 2), -depth);
	return positions;
}

const square = {
	pointSizeScaleFactor: 4,
	pointSizeMinValue: 4,
	pointSizeMaxValue: 4,
	emissive: 0xffffff,
};
const camera = {
	type: 'orthographic',
	left: 0,
	right: SIZE,
	top: 0,
	bottom: -SIZE,
	near: 1,
	far: 20,
};

function scene({ edl, meshes = [], near = true }) {
	return {
		width: SIZE,
		height: SIZE,
		camera,
		clouds: [
			{ positions: layer([0, SIZE], [0, SIZE], 8), material: square },
			...(near ? [{ positions: layer([0, 32], [0, SIZE], 4), material: square }] : []),
		],
		meshes,
		edl,
	};
}

async function render(description) {
	const { image } = await harness.call('render', description);
	expect(harness.errors).toEqual([]);
	return new Pixels(image);
}

/** The formula: exp(−Σ_nearer (log2 d − log2 d_n) / N · 300 · strength), on linear white. */
const shaded = (nearer, ratio, neighbours) =>
	encodeSRGB8(Array(3).fill(Math.exp((-nearer * Math.log2(ratio) * 300 * STRENGTH) / neighbours)));
// Beside a straight edge, the nearer neighbours: the one across it (4), and its two diagonals (8).
const ACROSS = { 4: 1, 8: 3 };

describe('eye-dome lighting', () => {
	for (const neighbours of [4, 8])
		it(`darkens the far side of a depth edge by the formula, and nothing else (${neighbours} neighbours)`, async () => {
			const plain = await render(scene({}));
			const lit = await render(scene({ edl: { strength: STRENGTH, radius: 1, neighbours } }));
			for (let y = 4; y < SIZE - 4; y++) {
				// x = 32: the far layer's first column; its neighbours across the edge are twice as near.
				expect(lit.at(32, y).slice(0, 3)).toEqual(shaded(ACROSS[neighbours], 8 / 4, neighbours));
				for (const x of [4, 20, 31, 33, 40, 60]) expect(lit.at(x, y)).toEqual(plain.at(x, y));
			}
			expect(shaded(ACROSS[neighbours], 2, neighbours)[0]).toBeLessThan(236); // a visible edge
		});

	it('never draws over a nearer mesh; the points behind its edge darken', async () => {
		const mesh = { width: 32, height: 32, position: [48, -48, -2], color: 0xff0000 };
		const plain = await render(scene({ meshes: [mesh], near: false }));
		const lit = await render(
			scene({ meshes: [mesh], near: false, edl: { strength: STRENGTH, radius: 1, neighbours: 8 } }),
		);
		let meshPixels = 0;
		for (const { x, y, rgba } of plain.where(([r, g, b]) => r === 255 && g === 0 && b === 0)) {
			meshPixels++;
			expect(lit.at(x, y), `mesh pixel ${x}, ${y}`).toEqual(rgba);
		}
		expect(meshPixels).toBe(32 * 32);
		// The point just left of the mesh's left edge: 3 neighbours 4× nearer (log2 = 2).
		expect(lit.at(31, 48).slice(0, 3)).toEqual(shaded(3, 8 / 2, 8));
	});

	it('shades sphere-depth splats as balls (rim darker than centre), flat ones not at all', async () => {
		const ball = (depth) => ({
			width: SIZE,
			height: SIZE,
			camera: { ...camera, far: 60 },
			clouds: [
				{
					// 40 px = 40 units across: the ball's front is 20 units nearer than its centre.
					positions: [32, -32, -30],
					material: {
						pointSizeScaleFactor: 40,
						pointSizeMinValue: 40,
						pointSizeMaxValue: 40,
						shape: 'round',
						depth,
						emissive: 0xffffff,
					},
				},
			],
			edl: { strength: 0.05, radius: 1.4 },
		});
		const sphere = await render(ball('sphere'));
		const flat = await render(ball('flat'));
		const centre = sphere.at(32, 32)[0];
		const rim = sphere.at(32 + 17, 32)[0];
		expect(centre).toBeGreaterThan(rim + 20);
		// Flat: one depth across the splat, so only its outline (background beside it) changes.
		expect(flat.at(32, 32)[0]).toBe(flat.at(32 + 17, 32)[0]);
	});
});
