// Splat sizes in a real browser against the float64 reference: the formula, the
// distance it uses, the pixel ratio, the device range, and the stiff cases
// (zero or negative denominators, r → 0, r huge, min > max, min = max = 0),
// plus points that must not be drawn (behind the camera, NaN or infinite).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { notBackground } from '../harness/pixels.js';
import { isPointDrawn, pointSize, splatPixels } from '@pointprops/pointprops-material/reference';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/material.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

async function render(description) {
	const result = await harness.call('render', description);
	return { ...result, image: new Pixels(result.image) };
}

const lit = notBackground([0, 0, 0], 8);

const sizeParams = (overrides) => ({
	pointSizeScaleFactor: 1,
	pointSizeMinValue: 1,
	pointSizeMaxValue: 1,
	attenuation: [1, 0, 0],
	...overrides,
});

/** One white point at eye-space `eye`, seen by a camera at the origin looking down −z. */
function singlePoint(params, eye, { camera, size = 65, pixelRatio = 1 } = {}) {
	const r = Math.hypot(...eye);
	return {
		width: size,
		height: size,
		pixelRatio,
		// Near and far scale with r so that 10⁶ and 10¹² units stay well inside the depth range.
		camera: camera ?? { type: 'perspective', fov: 60, near: r / 10, far: r * 10 },
		clouds: [{ positions: eye, material: params }],
	};
}

async function measuredSize(description) {
	const { image } = await render(description);
	const box = image.bounds(lit);
	return box ? Math.max(box.width, box.height) : 0;
}

describe('the attenuated size', () => {
	const cases = [
		['X3D defaults', sizeParams(), 10],
		[
			'a linear term',
			sizeParams({ pointSizeScaleFactor: 40, pointSizeMaxValue: 50, attenuation: [1, 0.1, 0] }),
			20,
		],
		[
			'the thesis settings (1 0 0.01, max = scale)',
			sizeParams({ pointSizeScaleFactor: 30, pointSizeMaxValue: 30, attenuation: [1, 0, 0.01] }),
			10,
		],
		[
			'attenuation 0 0 0: the limit, max',
			sizeParams({ pointSizeScaleFactor: 5, pointSizeMaxValue: 21, attenuation: [0, 0, 0] }),
			10,
		],
		[
			'negative components count as 0',
			sizeParams({ pointSizeScaleFactor: 100, pointSizeMaxValue: 60, attenuation: [-1, 0.5, -2] }),
			10,
		],
		['min > max: max', sizeParams({ pointSizeMinValue: 30, pointSizeMaxValue: 9 }), 10],
		[
			'r = 10⁶',
			sizeParams({
				pointSizeScaleFactor: 1.5e13,
				pointSizeMinValue: 0,
				pointSizeMaxValue: 100,
				attenuation: [0, 0, 1],
			}),
			1e6,
		],
		[
			'r = 10⁶, clamped to min',
			sizeParams({ pointSizeMinValue: 3, pointSizeMaxValue: 100, attenuation: [1, 1, 1] }),
			1e6,
		],
		[
			'r = 10¹², quadratic',
			sizeParams({
				pointSizeScaleFactor: 1.7e25,
				pointSizeMinValue: 0,
				pointSizeMaxValue: 100,
				attenuation: [0, 0, 1],
			}),
			1e12,
		],
		[
			'r = 10¹², linear',
			sizeParams({
				pointSizeScaleFactor: 1.1e13,
				pointSizeMinValue: 0,
				pointSizeMaxValue: 100,
				attenuation: [0, 1, 0],
			}),
			1e12,
		],
	];
	for (const [name, params, r] of cases) {
		it(`${name}: within 1 px of the reference`, async () => {
			const expected = pointSize(params, [0, 0, -r], 1, harness.webgl.pointSizeRange);
			expect(
				Math.abs((await measuredSize(singlePoint(params, [0, 0, -r]))) - expected),
			).toBeLessThanOrEqual(1);
		});
	}

	it('min = max = 0 draws one pixel, the device minimum', async () => {
		const params = sizeParams({ pointSizeMinValue: 0, pointSizeMaxValue: 0 });
		const { image } = await render(singlePoint(params, [0, 0, -10]));
		expect(pointSize(params, [0, 0, -10], 1, harness.webgl.pointSizeRange)).toBe(1);
		expect(image.count(lit)).toBe(1);
	});

	it('uses the eye-space Euclidean distance, not the depth', async () => {
		// r = 5 at depth 4: 100 / r = 20 px, where the depth would give 25 px.
		const params = sizeParams({
			pointSizeScaleFactor: 100,
			pointSizeMaxValue: 100,
			attenuation: [0, 1, 0],
		});
		const description = singlePoint(params, [3, 0, -4], {
			size: 129,
			camera: { type: 'perspective', fov: 90, near: 0.1, far: 100 },
		});
		const size = await measuredSize(description);
		expect(Math.abs(size - pointSize(params, [3, 0, -4]))).toBeLessThanOrEqual(1);
		expect(Math.abs(size - 25)).toBeGreaterThan(2);
	});

	it('at r → 0 (a point at the eye, orthographic camera with near < 0)', async () => {
		const camera = {
			type: 'orthographic',
			left: -1,
			right: 1,
			top: 1,
			bottom: -1,
			near: -1,
			far: 1,
		};
		for (const params of [
			sizeParams({ pointSizeScaleFactor: 30, pointSizeMaxValue: 40, attenuation: [2, 1, 1] }),
			sizeParams({ pointSizeScaleFactor: 30, pointSizeMaxValue: 25, attenuation: [0, 1, 0] }),
		]) {
			const expected = pointSize(params, [0, 0, 0]);
			expect(
				Math.abs((await measuredSize(singlePoint(params, [0, 0, 0], { camera }))) - expected),
			).toBeLessThanOrEqual(1);
		}
	});

	it('is in CSS pixels times the renderer’s pixel ratio', async () => {
		const params = sizeParams({ pointSizeScaleFactor: 7, pointSizeMaxValue: 7 });
		const { image } = await render(singlePoint(params, [0, 0, -10], { size: 33, pixelRatio: 2 }));
		expect(image.width).toBe(66);
		expect(image.bounds(lit).width).toBe(pointSize(params, [0, 0, -10], 2)); // 14, on a pixel corner
	});
});

describe('the device range', () => {
	it('clamps sizes far above the GPU maximum to it, and reports it once', async () => {
		// A point on the top-left pixel's centre: the canvas shows the right half of the
		// splat, so a 520 px canvas measures up to 1039 px splats.
		const [, deviceMax] = harness.webgl.pointSizeRange;
		const params = sizeParams({ pointSizeScaleFactor: 1e6, pointSizeMaxValue: 1e6 });
		const camera = {
			type: 'orthographic',
			left: 0,
			right: 520,
			top: 520,
			bottom: 0,
			near: -1,
			far: 1,
		};
		const description = {
			width: 520,
			height: 520,
			camera,
			clouds: [{ positions: [0.5, 519.5, 0], material: params }],
		};
		const result = await render(description);
		const expected = splatPixels(
			[0.5, 0.5],
			pointSize(params, [0, 0, 0], 1, harness.webgl.pointSizeRange),
		).filter(({ x, y }) => x < 520 && y < 520);
		const expectedWidth = expected.reduce((widest, { x }) => Math.max(widest, x + 1), 0);
		expect(Math.abs(result.image.bounds(lit).width - expectedWidth)).toBeLessThanOrEqual(1);
		expect(result.clampedToDeviceRange).toEqual([true]);
		expect(result.events).toEqual([{ size: 1e6, range: [1, deviceMax] }]);
		expect(result.warnings.filter((w) => /GPU's maximum/.test(w))).toHaveLength(1);
	});

	it('reports nothing when the sizes fit', async () => {
		const result = await render(
			singlePoint(sizeParams({ pointSizeScaleFactor: 20, pointSizeMaxValue: 20 }), [0, 0, -1]),
		);
		expect(result.clampedToDeviceRange).toEqual([false]);
		expect(result.events).toEqual([]);
	});
});

describe('points that are not drawn', () => {
	const camera = { type: 'perspective', fov: 60, near: 0.1, far: 100 };
	const material = {
		pointSizeScaleFactor: 9,
		pointSizeMaxValue: 40,
		shape: 'round',
		lighting: 'sphere',
	};
	const huge = { pointSizeScaleFactor: 500, pointSizeMaxValue: 500 };
	const scene = (...clouds) => ({ width: 64, height: 64, camera, headlight: {}, clouds });
	const front = { positions: [-1, 0, -10, 1, 0.5, -8], material };
	const clip = (projection, [x, y, z]) =>
		[0, 1, 2, 3].map(
			(row) =>
				projection[row] * x +
				projection[4 + row] * y +
				projection[8 + row] * z +
				projection[12 + row],
		);

	it('behind the camera: nothing, however large', async () => {
		const behind = [
			[0, 0, 10],
			[0.2, 0.1, 0.5],
			[0, 0, 1e-3],
		];
		const alone = await render(scene(front));
		const withBehind = await render(scene(front, { positions: behind.flat(), material: huge }));
		// The camera sits at the origin, unrotated: eye space is world space.
		for (const position of behind)
			expect(isPointDrawn(clip(alone.projectionMatrix, position))).toBe(false);
		expect(alone.image.count(lit)).toBeGreaterThan(50);
		expect(withBehind.image.data).toEqual(alone.image.data);
	});

	it('NaN or infinite positions: not drawn, and nothing else affected', async () => {
		const bad = [
			['NaN', 0, -10],
			[0, 'Infinity', -10],
			['-Infinity', 'NaN', 'Infinity'],
			[1e39, 0, -10], // finite in JS, Infinity in Float32
		];
		const alone = await render(scene(front));
		const interleaved = [
			...bad[0],
			...bad[1],
			...front.positions.slice(0, 3),
			...bad[2],
			...bad[3],
			...front.positions.slice(3),
		];
		const mixed = await render(
			scene({ positions: interleaved, material }, { positions: bad.flat(), material: huge }),
		);
		for (const position of bad) {
			const float32 = Float32Array.from(position.map(Number));
			expect(isPointDrawn(clip(alone.projectionMatrix, float32))).toBe(false);
		}
		expect(mixed.image.data).toEqual(alone.image.data);
		expect(harness.errors).toEqual([]);
	});
});

describe('round splats of about a pixel', () => {
	it('keep the fragment nearest their centre, wherever the centre falls in its pixel', async () => {
		// 100 points of 1 px on a 10 × 10 grid, 6 px apart, each centre at another offset inside its pixel.
		const positions = [];
		for (let j = 0; j < 10; j++) {
			for (let i = 0; i < 10; i++) {
				positions.push(i * 6 + 3 + (i - 4.5) / 10, j * 6 + 3 + (j - 4.5) / 10, 0);
			}
		}
		const camera = {
			type: 'orthographic',
			left: 0,
			right: 60,
			top: 60,
			bottom: 0,
			near: -1,
			far: 1,
		};
		for (const shape of ['round', 'square']) {
			const { image } = await render({
				width: 60,
				height: 60,
				camera,
				clouds: [{ positions, material: { ...sizeParams(), shape } }],
			});
			expect(image.count(lit)).toBe(100);
		}
	});
});
