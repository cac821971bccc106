// The harness itself: a real headless Chromium renders a triangle and a point
// through WebGL2 and the pixels come back where they were drawn.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/smoke.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

describe('browser harness', () => {
	it('renders with WebGL2 (SwiftShader on machines without a GPU)', () => {
		expect(harness.webgl.webgl2).toBe(true);
		expect(harness.webgl.renderer).toMatch(/\S/);
		expect(harness.webgl.pointSizeRange[1]).toBeGreaterThanOrEqual(1);
	});

	it('reads back a triangle and a point at their pixels', async () => {
		const image = new Pixels(await harness.call('triangleAndPoint'));
		expect(image.width).toBe(64);
		// The triangle covers the lower-left quarter's lower-left half: (-1,-1) (0,-1) (-1,0).
		expect(image.at(4, 60)).toEqual([255, 0, 0, 255]);
		expect(image.at(20, 60)).toEqual([255, 0, 0, 255]); // inside, near its base
		expect(image.at(28, 36)).toEqual([0, 0, 0, 255]); // beyond its hypotenuse
		// The point sits on a pixel centre, (48.5, 15.5) in window pixels, so its 9 px square is exact.
		const green = image.bounds(([r, g, b]) => g > 200 && r < 50 && b < 50);
		expect(green).toEqual({ minX: 44, minY: 11, maxX: 52, maxY: 19, width: 9, height: 9 });
		expect(image.count(([r, g, b]) => r > 200 && g < 50 && b < 50)).toBeGreaterThan(400);
		expect(harness.errors).toEqual([]);
	});
});
