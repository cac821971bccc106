// The colour model in the browser: with 'x3d' (the default) vertex colours are
// interpolated and textures modulated as sRGB numbers, as X3D browsers do; with
// 'linear' in linear RGB, as three.js does. Each expectation is computed here in
// float64 and compared within 2/255.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { linearToSRGB, srgbToLinear } from '../support/x3d-lighting.js';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const SIZE = 64;
const TAN = Math.tan(Math.PI / 8);
const byte = (c) => Math.round(255 * Math.min(1, Math.max(0, c)));

async function render(shapes, colorModel) {
	const text = `<X3D version='4.0'><Scene><NavigationInfo headlight='false'/><Viewpoint position='0 0 10'/>${shapes}</Scene></X3D>`;
	const { image, warnings } = await harness.call('renderStill', text, {
		size: SIZE,
		options: { colorModel },
	});
	expect(warnings).toEqual([]);
	return new Pixels(image);
}

const close = (got, want) => {
	for (let k = 0; k < 3; k++)
		expect(Math.abs(got[k] - want[k]), `${got} vs ${want}`).toBeLessThanOrEqual(2);
};

// A 10 m quad filling the view, red on its left edge, blue on its right, unlit (no Appearance).
const GRADIENT = `<Shape><IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='-5 -5 0 5 -5 0 5 5 0 -5 5 0'/>
	<Color color='1 0 0 0 0 1 0 0 1 1 0 0'/></IndexedFaceSet></Shape>`;

describe('colour model', () => {
	for (const colorModel of ['x3d', 'linear']) {
		it(`${colorModel}: vertex colours interpolated in ${colorModel === 'x3d' ? 'sRGB' : 'linear RGB'}`, async () => {
			const pixels = await render(GRADIENT, colorModel);
			for (const i of [8, 24, 32, 40, 56]) {
				const t = ((((i + 0.5) / SIZE) * 2 - 1) * TAN * 10 + 5) / 10; // red → blue across the quad
				const want =
					colorModel === 'x3d'
						? [byte(1 - t), 0, byte(t)]
						: [byte(linearToSRGB(1 - t)), 0, byte(linearToSRGB(t))];
				close(pixels.at(i, 32), want);
			}
		});

		it(`${colorModel}: a point sprite's texture modulates the point colour in ${colorModel === 'x3d' ? 'sRGB' : 'linear RGB'}`, async () => {
			// Colour 0.2 × texel 0x33 (0.2): 0.04 in sRGB (10/255); ≈ 0 in linear RGB.
			const pixels = await render(
				`<Shape><Appearance><PointProperties pointSizeScaleFactor='16' pointSizeMaxValue='16'/><PixelTexture image='1 1 1 0x33'/></Appearance>
				<PointSet><Coordinate point='0 0 0'/><Color color='0.2 0.2 0.2'/></PointSet></Shape>`,
				colorModel,
			);
			const texel = 0x33 / 255;
			const c =
				colorModel === 'x3d' ? 0.2 * texel : linearToSRGB(srgbToLinear(0.2) * srgbToLinear(texel));
			close(pixels.at(32, 32), [byte(c), byte(c), byte(c)]);
		});
	}
});
