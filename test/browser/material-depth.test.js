// depth 'sphere': overlapping splats intersect like spheres, pixel by pixel as the
// reference predicts, also against flat-depth splats (three's own depth) and with
// logarithmic or reversed depth buffers; with flat depth the nearer centre hides the other.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import {
	sphereFragmentDepth,
	splatEyeRadius,
	splatPixels,
} from '@pointprops/pointprops-material/reference';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/material.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const SIZE = 96;
const SPLAT = 40; // px; attenuation 1 0 0 keeps it constant
const COLORS = { red: 0xff0000, green: 0x00ff00, blue: 0x0000ff };

function transform(matrix, [x, y, z]) {
	return [0, 1, 2, 3].map(
		(row) => matrix[row] * x + matrix[4 + row] * y + matrix[8 + row] * z + matrix[12 + row],
	);
}

/** Which splat the reference sees in front at each pixel: its name, or 'ambiguous'. */
function expectedWinners(projection, splats) {
	const winners = new Map();
	const depths = new Map();
	for (const { eye, name, depth: mode } of splats) {
		const clip = transform(projection, eye);
		const center = [
			((clip[0] / clip[3]) * 0.5 + 0.5) * SIZE,
			(0.5 - (clip[1] / clip[3]) * 0.5) * SIZE,
		];
		// A flat splat is a sphere of radius 0: every fragment at the centre's depth.
		const radius = mode === 'sphere' ? splatEyeRadius(SPLAT, clip[3], projection, SIZE) : 0;
		for (const { x, y, pointCoord } of splatPixels(center, SPLAT)) {
			const r = Math.hypot(pointCoord[0] * 2 - 1, pointCoord[1] * 2 - 1);
			const key = y * SIZE + x;
			if (Math.abs(r - 1) < 1 / SPLAT) {
				winners.set(key, 'ambiguous');
				continue;
			}
			if (r > 1 || winners.get(key) === 'ambiguous') continue;
			const depth = sphereFragmentDepth(projection, eye, radius, pointCoord);
			const previous = depths.get(key);
			if (previous !== undefined && Math.abs(previous - depth) < 1e-5) {
				winners.set(key, 'ambiguous');
			} else if (previous === undefined || depth < previous) {
				winners.set(key, name);
				depths.set(key, depth);
			}
		}
	}
	return winners;
}

/** Renders the splats ({ eye, name, depth }) and counts pixels where another one than the reference's is in front. */
async function compareDepths(camera, splats, rendererOptions) {
	const description = {
		width: SIZE,
		height: SIZE,
		camera,
		clouds: splats.map(({ eye, name, depth }) => ({
			positions: eye,
			material: {
				pointSizeScaleFactor: SPLAT,
				pointSizeMaxValue: SPLAT,
				shape: 'round',
				emissive: COLORS[name],
				depth,
			},
		})),
	};
	const result = await harness.call('render', { ...description, rendererOptions });
	const image = new Pixels(result.image);
	// Logarithmic and reversed depth buffers order fragments as the standard one does,
	// so the reference always works with the standard projection (reversed changes it).
	const { projectionMatrix } = rendererOptions ? await harness.call('render', description) : result;
	let mismatches = 0;
	const counts = Object.fromEntries(splats.map(({ name }) => [name, 0]));
	for (const [key, name] of expectedWinners(projectionMatrix, splats)) {
		if (name === 'ambiguous') continue;
		counts[name]++;
		const want = [16, 8, 0].map((shift) => (COLORS[name] >> shift) & 255);
		const got = image.at(key % SIZE, Math.floor(key / SIZE));
		if (want.some((c, k) => Math.abs(c - got[k]) > 2)) mismatches++;
	}
	expect(harness.errors).toEqual([]);
	return { mismatches, counts, image };
}

describe("depth: 'sphere'", () => {
	const perspective = { type: 'perspective', fov: 60, near: 1, far: 50 };
	// Green's centre is behind red's, but its bulge reaches in front of red's rim.
	const spheres = [
		{ eye: [-0.8, 0, -10], name: 'red', depth: 'sphere' },
		{ eye: [0.8, 0.2, -10.8], name: 'green', depth: 'sphere' },
	];
	// A flat splat between them, at a depth three.js computes itself.
	const mixed = [...spheres, { eye: [0, -0.9, -9.6], name: 'blue', depth: 'flat' }];

	it('intersects overlapping splats like spheres (perspective)', async () => {
		const { mismatches, counts } = await compareDepths(perspective, spheres);
		expect(mismatches).toBe(0);
		expect(counts.red).toBeGreaterThan(500);
		expect(counts.green).toBeGreaterThan(500);
	});

	it('and under an orthographic camera', async () => {
		const orthographic = {
			type: 'orthographic',
			left: -4,
			right: 4,
			top: 4,
			bottom: -4,
			near: 0,
			far: 20,
		};
		const { mismatches, counts } = await compareDepths(orthographic, [
			{ eye: [-0.6, 0, -10], name: 'red', depth: 'sphere' },
			{ eye: [0.6, 0.1, -10.4], name: 'green', depth: 'sphere' },
			{ eye: [0, -0.7, -10.1], name: 'blue', depth: 'flat' },
		]);
		expect(mismatches).toBe(0);
		expect(Math.min(counts.red, counts.green, counts.blue)).toBeGreaterThan(150);
	});

	for (const rendererOptions of [
		{},
		{ logarithmicDepthBuffer: true },
		{ reversedDepthBuffer: true },
	]) {
		const name = Object.keys(rendererOptions)[0] ?? 'the standard depth buffer';
		it(`agrees with flat splats' depth, with ${name}`, async () => {
			const { mismatches, counts } = await compareDepths(perspective, mixed, rendererOptions);
			expect(mismatches).toBe(0);
			expect(Math.min(counts.red, counts.green, counts.blue)).toBeGreaterThan(200);
		});
	}

	it('differs from the default flat depth, where the nearer centre hides the farther splat', async () => {
		const flat = await compareDepths(
			perspective,
			spheres.map((s) => ({ ...s, depth: 'flat' })),
		);
		const sphere = await compareDepths(perspective, spheres);
		expect(flat.mismatches).toBe(0);
		expect(sphere.counts.green).toBeGreaterThan(flat.counts.green + 50);
	});
});
