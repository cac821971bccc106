// Georeferenced coordinates: a 0.1-unit grid 6.26·10⁶ units from the origin draws
// the same image as at the origin, when positions are stored relative to a local
// origin carried by Object3D.position (three.js builds modelView in float64).
// The control, the same grid in absolute float32 coordinates, is visibly broken.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/material.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const FAR = 6.26e6; // y of append-bug.laz, where float32 spacing is 0.5
const SIZE = 128;
const material = {
	pointSizeScaleFactor: 9,
	pointSizeMaxValue: 4,
	attenuation: [0, 1, 0],
	shape: 'round',
	lighting: 'sphere',
	color: 0x80c0ff,
};

/** A 21 × 21 grid, 0.1 apart, in the plane z = 0, as positions relative to its corner. */
function gridPositions(offset = [0, 0, 0]) {
	const positions = [];
	for (let j = 0; j <= 20; j++) {
		for (let i = 0; i <= 20; i++)
			positions.push(offset[0] + i * 0.1, offset[1] + j * 0.1, offset[2]);
	}
	return positions;
}

function scene(origin, cloud) {
	const [x, y, z] = origin;
	return {
		width: SIZE,
		height: SIZE,
		camera: {
			type: 'perspective',
			fov: 50,
			near: 0.1,
			far: 100,
			position: [x + 1.2, y + 0.9, z + 3],
			lookAt: [x + 1, y + 1, z],
		},
		headlight: { intensity: 1 },
		ambientLight: { color: 0xffffff, intensity: 0.3 },
		clouds: [{ material, ...cloud }],
	};
}

async function render(description) {
	const image = new Pixels((await harness.call('render', description)).image);
	expect(harness.errors).toEqual([]);
	return image;
}

/** Pixels of `a` with no pixel within 1 px in `b` of the same colour (±2 per channel). */
function unmatched(a, b) {
	let count = 0;
	for (let y = 0; y < a.height; y++) {
		for (let x = 0; x < a.width; x++) {
			const colour = a.at(x, y);
			let found = false;
			for (let dy = -1; dy <= 1 && !found; dy++) {
				for (let dx = -1; dx <= 1 && !found; dx++) {
					const [u, v] = [x + dx, y + dy];
					if (u < 0 || v < 0 || u >= b.width || v >= b.height) continue;
					found = b.at(u, v).every((c, k) => Math.abs(c - colour[k]) <= 2);
				}
			}
			if (!found) count++;
		}
	}
	return count;
}

describe('a cloud 6.26·10⁶ units from the origin', () => {
	it('renders like the same cloud at the origin, within 1 px', async () => {
		const atOrigin = await render(scene([0, 0, 0], { positions: gridPositions() }));
		const far = await render(
			scene([0, FAR, 0], { positions: gridPositions(), position: [0, FAR, 0] }),
		);
		expect(atOrigin.count(([r, g, b]) => r + g + b > 60)).toBeGreaterThan(2000); // 441 splats
		expect(unmatched(far, atOrigin)).toBe(0);
		expect(unmatched(atOrigin, far)).toBe(0);
	});

	it('jitters when stored in absolute float32 coordinates (the control)', async () => {
		const atOrigin = await render(scene([0, 0, 0], { positions: gridPositions() }));
		const absolute = await render(scene([0, FAR, 0], { positions: gridPositions([0, FAR, 0]) }));
		const litPixels = atOrigin.count(([r, g, b]) => r + g + b > 60);
		// Rows 0.1 apart snap to float32's 0.5 spacing: a large part of the image moves.
		expect(unmatched(absolute, atOrigin)).toBeGreaterThan(0.1 * litPixels);
	});
});
