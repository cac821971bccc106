// X3D animations played by an AnimationMixer in a real browser: a camera flight
// through its parent Transform (as in the thesis, Listing 3.3) moves the image of
// a Box by the float64 projection, and a ColorInterpolator routed to a Material's
// emissiveColor changes the drawn colour.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { notBackground } from '../harness/pixels.js';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const SIZE = 64;
const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const toSRGB8 = (c) =>
	Math.round(255 * (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055));

describe('X3D animations in the browser', () => {
	it('fly the camera: the Box moves across the image as the projection says', async () => {
		// The camera's Transform moves 3 m along +x over 10 s; a thin emissive Box at the origin.
		const text = `<X3D version='4.0'><Scene>
			<Transform DEF='vpTrans'><Viewpoint DEF='vp' position='0 0 10' fieldOfView='0.7853981633974483'/></Transform>
			<Shape><Appearance><Material emissiveColor='1 1 1'/></Appearance><Box size='1 1 0.001'/></Shape>
			<TimeSensor DEF='time' cycleInterval='10' loop='false'/>
			<PositionInterpolator DEF='trans' key='0 1' keyValue='0 0 0 3 0 0'/>
			<ROUTE fromNode='time' fromField='fraction_changed' toNode='trans' toField='set_fraction'/>
			<ROUTE fromNode='trans' fromField='value_changed' toNode='vpTrans' toField='translation'/>
		</Scene></X3D>`;
		const times = [0, 2.5, 5, 10, 12];
		const { images, warnings, clips } = await harness.call('renderAnimated', text, times);
		expect(warnings).toEqual([]);
		expect(clips).toBe(1);
		const lit = notBackground([0, 0, 0], 64);
		images.forEach((data, i) => {
			const box = new Pixels(data).bounds(lit);
			const shift = 3 * Math.min(times[i] / 10, 1);
			// The Box's face, at depth 10, spans x ∈ [−0.5, 0.5] − shift in the camera's frame.
			const toPixel = (x) => ((x / (10 * Math.tan(Math.PI / 8)) + 1) / 2) * SIZE;
			expect(Math.abs(box.minX - toPixel(-0.5 - shift))).toBeLessThanOrEqual(1);
			expect(Math.abs(box.maxX + 1 - toPixel(0.5 - shift))).toBeLessThanOrEqual(1);
			expect(box.height).toBeGreaterThan(4);
		});
	});

	it('change a Material colour with a ColorInterpolator (interpolated in HSV)', async () => {
		const text = `<X3D version='4.0'><Scene>
			<Viewpoint position='0 0 10'/>
			<Shape><Appearance><Material DEF='mat' diffuseColor='0 0 0' emissiveColor='1 0 0'/></Appearance><Box/></Shape>
			<TimeSensor DEF='time' cycleInterval='4'/>
			<ColorInterpolator DEF='fade' key='0 1' keyValue='1 0 0 0 0 1'/>
			<ROUTE fromNode='time' fromField='fraction_changed' toNode='fade' toField='set_fraction'/>
			<ROUTE fromNode='fade' fromField='value_changed' toNode='mat' toField='emissiveColor'/>
		</Scene></X3D>`;
		const { images } = await harness.call('renderAnimated', text, [0, 1, 2, 4]);
		const centres = images.map((data) => new Pixels(data).at(32, 32).slice(0, 3));
		// HSV from red (0°) to blue (240°) the short way, through magenta (300°): hue 360° − 120°·f, s = v = 1.
		const hsv = (fraction) => {
			const hue = (360 - 120 * fraction) % 360;
			const rgb =
				hue === 0 ? [1, 0, 0] : hue >= 300 ? [1, 0, (360 - hue) / 60] : [(hue - 240) / 60, 0, 1];
			return rgb.map((c) => toSRGB8(toLinear(c)));
		};
		[0, 0.25, 0.5, 1].forEach((fraction, i) => {
			const want = hsv(fraction);
			for (let c = 0; c < 3; c++)
				expect(
					Math.abs(centres[i][c] - want[c]),
					`f ${fraction}: ${centres[i]} vs ${want}`,
				).toBeLessThanOrEqual(2);
		});
	});
});
