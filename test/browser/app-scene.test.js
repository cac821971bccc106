// Day-one usage in a real renderer: the README's `scene.add(result.scene)` draws
// the X3D Background (three.js reads `background` only of the scene given to
// render()), and what each colour model writes to an sRGB and to a linear output.
// Expected bytes are computed here in float64 and compared within 2/255.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { srgbToLinear } from '../support/x3d-lighting.js';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const byte = (c) => Math.round(255 * Math.min(1, Math.max(0, c)));
const close = (got, want, what) => {
	for (let k = 0; k < 3; k++)
		expect(Math.abs(got[k] - want[k]), `${what}: ${got} vs ${want}`).toBeLessThanOrEqual(2);
};

describe("the README's scene.add(result.scene)", () => {
	it('draws the X3D Background behind the scene', async () => {
		const sky = [0.2, 0.4, 0.6];
		const text = `<X3D version='4.0'><Scene><Viewpoint position='0 0 10'/>
			<Background skyColor='${sky.join(' ')}'/>
			<Shape><Appearance><UnlitMaterial emissiveColor='1 1 0'/></Appearance><Box size='1 1 1'/></Shape>
		</Scene></X3D>`;
		const { image, warnings } = await harness.call('renderInAppScene', text, { size: 32 });
		expect(warnings).toEqual([]);
		const pixels = new Pixels(image);
		// The background colour is sRGB in X3D; on the (default) sRGB output it is the file's numbers.
		close(pixels.at(1, 1), sky.map(byte), 'corner');
		close(pixels.at(16, 16), [255, 255, 0], 'box');
	});
});

// Each colour model assumes renderer.outputColorSpace = SRGBColorSpace (three's default)
// for display: the canvas then shows the file's sRGB numbers. With a linear output
// (for a pass chain that encodes later) both write linear values, as three.js does.
const COLOR = [0.5, 0.25, 0.75];
const SCENE = `<X3D version='4.0'><Scene><NavigationInfo headlight='false'/><Viewpoint position='0 0 10'/>
	<Shape><Appearance><UnlitMaterial emissiveColor='${COLOR.join(' ')}'/></Appearance>
		<IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='-5 -2 0 -1 -2 0 -1 2 0 -5 2 0'/></IndexedFaceSet></Shape>
	<Shape><Appearance><Material diffuseColor='0 0 0' emissiveColor='${COLOR.join(' ')}'/></Appearance>
		<IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='1 -2 0 5 -2 0 5 2 0 1 2 0'/></IndexedFaceSet></Shape>
	<Shape><Appearance><Material emissiveColor='${COLOR.join(' ')}'/>
		<PointProperties pointSizeScaleFactor='8' pointSizeMaxValue='8'/></Appearance>
		<PointSet><Coordinate point='0 3 0'/></PointSet></Shape>
</Scene></X3D>`;
// 64 px over 2·10·tan(π/8) units: about 7.7 px per unit.
const SPOTS = { UnlitMaterial: [9, 32], Material: [55, 32], 'PointProperties point': [32, 9] };

describe('colour models against the output colour space', () => {
	for (const colorModel of ['x3d', 'linear']) {
		for (const outputColorSpace of ['srgb', 'srgb-linear']) {
			it(`${colorModel} on a ${outputColorSpace} output`, async () => {
				const { image, warnings } = await harness.call('renderStill', SCENE, {
					size: 64,
					options: { colorModel },
					outputColorSpace,
				});
				expect(warnings).toEqual([]);
				const pixels = new Pixels(image);
				const want = (outputColorSpace === 'srgb' ? COLOR : COLOR.map(srgbToLinear)).map(byte);
				for (const [what, [x, y]] of Object.entries(SPOTS)) close(pixels.at(x, y), want, what);
			});
		}
	}
});
