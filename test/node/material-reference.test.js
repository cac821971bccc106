// The float64 oracle itself: its formulas and edge-case rules, checked by hand.
import { describe, expect, it } from 'vitest';
import {
	MAX_DISTANCE,
	attenuatedSize,
	blendOverSRGB8,
	coneFalloff,
	distanceFalloff,
	encodeSRGB8,
	fragmentColor,
	incidentLight,
	isPointDrawn,
	linearToSrgb,
	pointSize,
	sampleSprite,
	specularFactor,
	sphereFragmentDepth,
	sphereNormal,
	splatEyeRadius,
	splatPixels,
	srgbToLinear,
	viewDistance,
} from '@pointprops/pointprops-material/reference';

const props = (overrides = {}) => ({
	pointSizeScaleFactor: 1,
	pointSizeMinValue: 1,
	pointSizeMaxValue: 1,
	attenuation: [1, 0, 0],
	...overrides,
});

const unlitMaterial = (overrides = {}) => ({
	color: [0.5, 0.5, 0.5],
	emissive: [1, 1, 1],
	specular: [0, 0, 0],
	shininess: 0.2,
	ambientIntensity: 0.2,
	opacity: 1,
	lighting: 'unlit',
	shape: 'square',
	colorMode: 'TEXTURE_AND_POINT_COLOR',
	additiveColorMode: false,
	alphaTest: 0,
	...overrides,
});

describe('size formula', () => {
	it('uses the eye-space Euclidean distance, not the depth', () => {
		expect(viewDistance([3, 0, -4])).toBe(5);
		const params = props({
			pointSizeScaleFactor: 100,
			pointSizeMaxValue: 100,
			attenuation: [0, 1, 0],
		});
		expect(pointSize(params, [3, 0, -4])).toBe(20);
	});

	it('is clamp(scale / (a + b·r + c·r²), min, max)', () => {
		const params = props({
			pointSizeScaleFactor: 100,
			pointSizeMinValue: 2,
			pointSizeMaxValue: 40,
			attenuation: [1, 0.5, 0.25],
		});
		expect(attenuatedSize(params, 2)).toBeCloseTo(100 / (1 + 1 + 1), 12);
		expect(attenuatedSize(params, 0)).toBe(40);
		expect(attenuatedSize(params, 1000)).toBe(2);
	});

	it('gives the limit, max, for a zero denominator (0 0 0, or r = 0 without a)', () => {
		const params = props({
			pointSizeScaleFactor: 5,
			pointSizeMaxValue: 12,
			attenuation: [0, 0, 0],
		});
		expect(attenuatedSize(params, 3)).toBe(12);
		expect(attenuatedSize({ ...params, attenuation: [0, 1, 1] }, 0)).toBe(12);
		expect(attenuatedSize({ ...params, pointSizeScaleFactor: 0 }, 3)).toBe(1);
	});

	it('treats negative attenuation components as 0, so the denominator is never negative', () => {
		const negative = props({
			pointSizeScaleFactor: 10,
			pointSizeMaxValue: 50,
			attenuation: [-1, 0.5, -3],
		});
		expect(attenuatedSize(negative, 4)).toBe(
			attenuatedSize({ ...negative, attenuation: [0, 0.5, 0] }, 4),
		);
	});

	it('yields max when min > max (what X3DOM does by setting min = max)', () => {
		expect(attenuatedSize(props({ pointSizeMinValue: 20, pointSizeMaxValue: 8 }), 1)).toBe(8);
	});

	it('draws min = max = 0 at the device minimum', () => {
		const params = props({ pointSizeMinValue: 0, pointSizeMaxValue: 0 });
		expect(attenuatedSize(params, 1)).toBe(0);
		expect(pointSize(params, [0, 0, -1], 1, [1, 1023])).toBe(1);
	});

	it('multiplies by the pixel ratio, then clamps to the device range', () => {
		const params = props({ pointSizeScaleFactor: 10, pointSizeMaxValue: 1e6 });
		expect(pointSize(params, [0, 0, -1], 2, [1, 1023])).toBe(20);
		expect(pointSize({ ...params, pointSizeScaleFactor: 1e5 }, [0, 0, -1], 2, [1, 1023])).toBe(
			1023,
		);
	});

	it('stays finite at huge distances and caps them at MAX_DISTANCE', () => {
		const params = props({
			pointSizeScaleFactor: 1e25,
			pointSizeMinValue: 0,
			pointSizeMaxValue: 100,
			attenuation: [0, 0, 1],
		});
		expect(attenuatedSize(params, 1e12)).toBeCloseTo(10, 12);
		expect(viewDistance([0, 0, -1e300])).toBe(MAX_DISTANCE);
		expect(attenuatedSize({ ...params, attenuation: [0, 0, 0] }, viewDistance([1e300, 0, 0]))).toBe(
			100,
		);
	});

	it('does not draw non-finite or clipped points', () => {
		expect(isPointDrawn([0, 0, 0, 1])).toBe(true);
		expect(isPointDrawn([NaN, 0, 0, 1])).toBe(false);
		expect(isPointDrawn([0, 0, Infinity, 1])).toBe(false);
		expect(isPointDrawn([0, 0, 1.5, -1])).toBe(false); // behind the camera: w < 0
	});
});

describe('splat coverage', () => {
	it('covers the pixel centres inside the square, with gl_PointCoord from the top-left', () => {
		const pixels = splatPixels([10.5, 20.5], 3);
		expect(pixels.map(({ x, y }) => [x, y])).toEqual([
			[9, 19],
			[10, 19],
			[11, 19],
			[9, 20],
			[10, 20],
			[11, 20],
			[9, 21],
			[10, 21],
			[11, 21],
		]);
		expect(pixels[0].pointCoord).toEqual([1 / 6, 1 / 6]);
		expect(pixels[4].pointCoord).toEqual([0.5, 0.5]);
	});

	it('covers 2 × 2 pixels for a 2 px point on a pixel corner', () => {
		expect(splatPixels([5, 5], 2)).toHaveLength(4);
	});
});

describe('colour', () => {
	it('round-trips sRGB with three.js constants', () => {
		for (const c of [0, 0.02, 0.2, 0.5, 0.8, 1])
			expect(linearToSrgb(srgbToLinear(c))).toBeCloseTo(c, 4);
		expect(encodeSRGB8([srgbToLinear(0.8), 0, 1])).toEqual([204, 0, 255]);
		expect(encodeSRGB8([2, -1, NaN].map((v) => (Number.isNaN(v) ? 0 : v)))).toEqual([255, 0, 0]);
	});

	it('blends on the encoded values, as the canvas does', () => {
		expect(blendOverSRGB8([1, 1, 1, 0.5], [0, 0, 100])).toEqual([128, 128, 178]);
	});

	it('shows unlit points in the emissive colour, or the vertex colour', () => {
		const params = unlitMaterial({ emissive: [0.1, 0.2, 0.3], opacity: 0.5 });
		expect(fragmentColor(params, [0.5, 0.5]).rgba).toEqual([0.1, 0.2, 0.3, 0.5]);
		expect(fragmentColor(params, [0.5, 0.5], { vertexColor: [1, 0, 0, 0.5] }).rgba).toEqual([
			1, 0, 0, 0.25,
		]);
	});

	it('discards outside the disc for round points only', () => {
		expect(fragmentColor(unlitMaterial({ shape: 'round' }), [0.02, 0.02]).discarded).toBe(true);
		expect(fragmentColor(unlitMaterial({ shape: 'round' }), [0.5, 0.02]).discarded).toBe(false);
		expect(fragmentColor(unlitMaterial(), [0.02, 0.02]).discarded).toBe(false);
		// A round 1 px splat keeps its one fragment wherever the centre falls in the pixel.
		expect(
			fragmentColor(unlitMaterial({ shape: 'round' }), [0.02, 0.02], { pointSize: 1 }).discarded,
		).toBe(false);
		expect(
			fragmentColor(unlitMaterial({ shape: 'round' }), [0.02, 0.02], { pointSize: 2 }).discarded,
		).toBe(true);
	});

	it('samples the whole texture upright, v = 1 at the top', () => {
		// 1 × 2: row 0 (v = 0, bottom) red, row 1 (top) green.
		const texture = { width: 1, height: 2, data: [255, 0, 0, 255, 0, 255, 0, 255] };
		expect(sampleSprite(texture, [0.5, 0.1])).toEqual([0, 1, 0, 1]);
		expect(sampleSprite(texture, [0.5, 0.9])).toEqual([1, 0, 0, 1]);
		expect(sampleSprite({ ...texture, srgb: true }, [0.5, 0.9])[0]).toBe(1);
	});

	it('combines texture and point colour by colour mode', () => {
		const texture = { width: 1, height: 1, data: [255, 128, 0, 128] };
		const texel = [1, 128 / 255, 0, 128 / 255];
		// Additive: 0.5 + 1 and 0.5 + 0.502 both clamp to 1.
		const base = unlitMaterial({ emissive: [0.5, 0.5, 0.5] });
		const at = (params) => fragmentColor(params, [0.5, 0.5], { texture }).rgba;
		expect(at({ ...base, colorMode: 'POINT_COLOR' })).toEqual([0.5, 0.5, 0.5, texel[3]]);
		expect(at({ ...base, colorMode: 'TEXTURE_COLOR', opacity: 0.5 })).toEqual([
			1,
			texel[1],
			0,
			texel[3] * 0.5,
		]);
		expect(at(base)).toEqual([0.5, 0.5 * texel[1], 0, texel[3]]);
		expect(at({ ...base, additiveColorMode: true })).toEqual([1, 1, 0.5, texel[3]]);
	});

	it('alpha-tests after combining', () => {
		const texture = { width: 1, height: 1, data: [255, 255, 255, 100] };
		expect(
			fragmentColor(unlitMaterial({ alphaTest: 0.5 }), [0.5, 0.5], { texture }).discarded,
		).toBe(true);
		expect(
			fragmentColor(unlitMaterial({ alphaTest: 0.3 }), [0.5, 0.5], { texture }).discarded,
		).toBe(false);
	});
});

describe('lighting', () => {
	const lit = unlitMaterial({
		lighting: 'sphere',
		color: [0.5, 0.25, 1],
		emissive: [0.01, 0.02, 0.03],
		specular: [0.2, 0.2, 0.2],
		shininess: 0.5,
		ambientIntensity: 0.4,
	});

	it('uses a hemisphere facing the viewer, y up, never sqrt of a negative at the corners', () => {
		expect(sphereNormal([0.5, 0.5])).toEqual([0, 0, 1]);
		const top = sphereNormal([0.5, 0]);
		expect(top[1]).toBeCloseTo(1, 12);
		const corner = sphereNormal([0, 0]);
		expect(corner.every(Number.isFinite)).toBe(true);
		expect(corner[2]).toBe(0);
		expect(Math.hypot(...corner)).toBeCloseTo(1, 12);
	});

	it("follows X3D's equation for a headlight at the splat's centre", () => {
		// three.js's units: a light of colour × intensity π·c is X3D's intensity c.
		const headlight = { direction: [0, 0, 1], color: [2 * Math.PI, 2 * Math.PI, 2 * Math.PI] };
		const ambientLight = [0.5 * Math.PI, 0.5 * Math.PI, 0.5 * Math.PI];
		const { rgba } = fragmentColor(lit, [0.5, 0.5], { lights: [headlight], ambientLight });
		// N = L = V = H: diffuse and specular terms are both at their maximum, 1.
		const expected = [0, 1, 2].map(
			(k) => lit.emissive[k] + 0.5 * lit.color[k] * 0.4 + 2 * (lit.color[k] + 0.2),
		);
		expect(rgba.slice(0, 3).map((v) => +v.toFixed(12))).toEqual(
			expected.map((v) => +v.toFixed(12)),
		);
	});

	it('adds lights one by one', () => {
		const a = { direction: [0, 0, 1], color: [1, 0, 0] };
		const b = { direction: [0.6, 0, 0.8], color: [0, 1, 0] };
		const one = (lights) => fragmentColor(lit, [0.3, 0.6], { lights }).rgba;
		const both = one([a, b]);
		const sum = [0, 1, 2].map((k) => one([a])[k] + one([b])[k] - lit.emissive[k]);
		both.slice(0, 3).forEach((v, k) => expect(v).toBeCloseTo(sum[k], 12));
	});

	it('takes pow(0, 0) as 1 for shininess 0 and gives 0 when L = −V', () => {
		expect(specularFactor(0, [0, 0, 1], [1, 0, 0], [0, 0, 1])).toBe(1);
		expect(specularFactor(0, [1, 0, 0], [-1, 0, 0], [0, 0, 1])).toBe(1); // N·H = 0: 0⁰ = 1
		expect(specularFactor(0.5, [0, 0, 1], [0, 0, -1], [0, 0, 1])).toBe(0);
	});

	it('goes to 0 continuously for grazing light (N·L → 0)', () => {
		const grazing = (angle) =>
			fragmentColor({ ...lit, emissive: [0, 0, 0], specular: [0, 0, 0] }, [0.5, 0.5], {
				lights: [
					{ direction: [Math.sin(angle), 0, Math.cos(angle)], color: [Math.PI, Math.PI, Math.PI] },
				],
			}).rgba[0];
		expect(grazing(Math.PI / 2)).toBeCloseTo(0, 12);
		expect(grazing(Math.PI / 2 - 1e-4)).toBeCloseTo(0.5 * 1e-4, 8);
		expect(grazing(Math.PI / 2 + 0.5)).toBe(0);
	});

	it("lights 'normals' points by their normal; a zero normal faces the viewer", () => {
		const params = { ...lit, lighting: 'normals' };
		const light = { direction: [0, 1, 0], color: [1, 1, 1] };
		const up = fragmentColor(params, [0.1, 0.9], { normal: [0, 5, 0], lights: [light] }).rgba;
		const side = fragmentColor(params, [0.1, 0.9], { normal: [1, 0, 0], lights: [light] }).rgba;
		expect(up[0]).toBeGreaterThan(side[0]);
		const zero = fragmentColor(params, [0.1, 0.9], { normal: [0, 0, 0], lights: [light] }).rgba;
		const facing = fragmentColor(params, [0.1, 0.9], { normal: [0, 0, 1], lights: [light] }).rgba;
		expect(zero).toEqual(facing);
	});
});

describe('point and spot lights', () => {
	it("fall off as three.js's lights do: 1 / d^decay, faded to 0 at the cut-off distance", () => {
		expect(distanceFalloff(4, 0, 2)).toBe(1 / 16);
		expect(distanceFalloff(4, 0, 0)).toBe(1); // decay 0: no falloff, and no pow(0, 0) at d = 0
		expect(distanceFalloff(0, 0, 0)).toBe(1);
		expect(distanceFalloff(0.01, 0, 2)).toBe(100); // floored at 0.01 like three
		expect(distanceFalloff(5, 10, 1)).toBeCloseTo((1 / 5) * (1 - 1 / 16) ** 2, 12);
		expect(distanceFalloff(12, 10, 1)).toBe(0);
	});

	it('have a smoothstep cone, a step when the penumbra is 0', () => {
		expect(coneFalloff(0.5, 0.9, 0.95)).toBe(1);
		expect(coneFalloff(0.5, 0.9, 0.7)).toBeCloseTo(0.5, 12);
		expect(coneFalloff(0.5, 0.9, 0.4)).toBe(0);
		expect(coneFalloff(0.8, 0.8, 0.8)).toBe(1);
		expect(coneFalloff(0.8, 0.8, 0.79)).toBe(0);
	});

	it('light a point from their position', () => {
		const point = { type: 'point', position: [0, 3, 4], color: [1, 1, 1], distance: 0, decay: 2 };
		const { direction, color } = incidentLight(point, [0, 0, 0]);
		expect(direction).toEqual([0, 0.6, 0.8]);
		expect(color).toEqual([1 / 25, 1 / 25, 1 / 25]);
		const spot = { ...point, type: 'spot', direction: [0, 0, 1], coneCos: 0.9, penumbraCos: 0.95 };
		expect(incidentLight(spot, [0, 0, 0]).color).toEqual([0, 0, 0]); // 0.8 < coneCos
		expect(incidentLight(point, [0, 3, 4]).direction).toEqual([0, 0, 1]); // light on the point
	});
});

describe('sphere depth', () => {
	it('puts the splat centre nearer than its rim, by the eye radius', () => {
		// A symmetric perspective projection, near 1, far 100.
		const [n, f] = [1, 100];
		const projection = [
			1,
			0,
			0,
			0,
			0,
			1,
			0,
			0,
			0,
			0,
			-(f + n) / (f - n),
			-1,
			0,
			0,
			(-2 * f * n) / (f - n),
			0,
		];
		const window = (z) => {
			const clipZ = projection[10] * z + projection[14];
			return 0.5 * (clipZ / -z) + 0.5;
		};
		expect(sphereFragmentDepth(projection, [0, 0, -10], 0.5, [0.5, 0.5])).toBeCloseTo(
			window(-9.5),
			12,
		);
		expect(sphereFragmentDepth(projection, [0, 0, -10], 0.5, [0, 0.5])).toBeCloseTo(
			window(-10),
			12,
		);
		expect(splatEyeRadius(20, 10, projection, 100)).toBe(2);
	});
});
