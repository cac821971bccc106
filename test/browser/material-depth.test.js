// depth 'sphere': overlapping splats intersect like spheres, pixel by pixel as the
// reference predicts; with the default flat depth the nearer centre hides the other.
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
const RED = [255, 0, 0];
const GREEN = [0, 255, 0];

const splat = (eye, emissive, depth) => ({
	positions: eye,
	material: {
		pointSizeScaleFactor: SPLAT,
		pointSizeMaxValue: SPLAT,
		shape: 'round',
		emissive,
		depth,
	},
});

function transform(matrix, [x, y, z]) {
	return [0, 1, 2, 3].map(
		(row) => matrix[row] * x + matrix[4 + row] * y + matrix[8 + row] * z + matrix[12 + row],
	);
}

/** Which splat the reference sees in front at each pixel: 'red', 'green', or 'ambiguous'. */
function expectedWinners(projection, splats, sphere) {
	const winners = new Map();
	const depths = new Map();
	for (const { eye, name } of splats) {
		const clip = transform(projection, eye);
		const center = [
			((clip[0] / clip[3]) * 0.5 + 0.5) * SIZE,
			(0.5 - (clip[1] / clip[3]) * 0.5) * SIZE,
		];
		const radius = sphere ? splatEyeRadius(SPLAT, clip[3], projection, SIZE) : 0;
		for (const { x, y, pointCoord } of splatPixels(center, SPLAT)) {
			const r = Math.hypot(pointCoord[0] * 2 - 1, pointCoord[1] * 2 - 1);
			const key = y * SIZE + x;
			if (Math.abs(r - 1) < 1 / SPLAT) {
				winners.set(key, 'ambiguous');
				continue;
			}
			if (r > 1) continue;
			const depth = sphereFragmentDepth(projection, eye, radius, pointCoord);
			const previous = depths.get(key);
			if (previous !== undefined && Math.abs(previous - depth) < 1e-5)
				winners.set(key, 'ambiguous');
			else if (winners.get(key) !== 'ambiguous' && (previous === undefined || depth < previous)) {
				winners.set(key, name);
				depths.set(key, depth);
			}
		}
	}
	return winners;
}

async function compareDepths(camera, redEye, greenEye, depth) {
	const description = {
		width: SIZE,
		height: SIZE,
		camera,
		clouds: [splat(redEye, 0xff0000, depth), splat(greenEye, 0x00ff00, depth)],
	};
	const result = await harness.call('render', description);
	const image = new Pixels(result.image);
	const splats = [
		{ eye: redEye, name: 'red' },
		{ eye: greenEye, name: 'green' },
	];
	const winners = expectedWinners(result.projectionMatrix, splats, depth === 'sphere');
	const colorOf = { red: RED, green: GREEN };
	let mismatches = 0;
	const counts = { red: 0, green: 0 };
	for (const [key, name] of winners) {
		if (name === 'ambiguous') continue;
		counts[name]++;
		const got = image.at(key % SIZE, Math.floor(key / SIZE)).slice(0, 3);
		if (got.some((c, k) => Math.abs(c - colorOf[name][k]) > 2)) mismatches++;
	}
	return { mismatches, counts, image };
}

describe("depth: 'sphere'", () => {
	const perspective = { type: 'perspective', fov: 60, near: 1, far: 50 };
	// The green splat's centre is behind the red one, but its bulge reaches in front of red's rim.
	const red = [-0.8, 0, -10];
	const green = [0.8, 0.2, -10.8];

	it('intersects overlapping splats like spheres (perspective)', async () => {
		const { mismatches, counts } = await compareDepths(perspective, red, green, 'sphere');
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
		const { mismatches, counts } = await compareDepths(
			orthographic,
			[-0.6, 0, -10],
			[0.6, 0.1, -10.4],
			'sphere',
		);
		expect(mismatches).toBe(0);
		expect(counts.green).toBeGreaterThan(300);
	});

	it('differs from the default flat depth, where the nearer centre hides the farther splat', async () => {
		const flat = await compareDepths(perspective, red, green, 'flat');
		const sphere = await compareDepths(perspective, red, green, 'sphere');
		expect(flat.mismatches).toBe(0);
		expect(sphere.counts.green).toBeGreaterThan(flat.counts.green + 50);
		const redAtOverlap = (image) => image.count(([r, g]) => r > 200 && g < 50);
		expect(redAtOverlap(flat.image)).toBeGreaterThan(redAtOverlap(sphere.image));
	});
});
