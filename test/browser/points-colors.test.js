// Per-point colours of a PointSet are uploaded as the file writes them (sRGB) and
// decoded in the shader: a Color of 0.5 reaches an sRGB canvas as 128, both through
// three.js's PointsMaterial (no PointProperties) and through PointPropertiesMaterial.
// Without the decode it would show sRGB(0.5) = 188.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

// X3D's default fieldOfView π/4 at distance 3, 16 px: half a pixel is 3·tan(π/8)/16 units,
// so this point projects onto the centre of pixel (8, 7).
const halfPixel = (3 * Math.tan(Math.PI / 8)) / 16;

const scene = (appearance) => `<X3D><Scene><Viewpoint position='0 0 3'/>
<Shape><Appearance>${appearance}</Appearance>
<PointSet><Coordinate point='${halfPixel} ${halfPixel} 0'/><Color color='0.5 0.25 1'/></PointSet></Shape></Scene></X3D>`;

async function centre(appearance) {
	const { image, warnings } = await harness.call('renderStill', scene(appearance), { size: 16 });
	expect(warnings).toEqual([]);
	return new Pixels(image).at(8, 7).slice(0, 3);
}

describe('PointSet colours', () => {
	const expected = [0.5, 0.25, 1].map((c) => Math.round(c * 255));

	it('reach the canvas as written through PointsMaterial', async () => {
		const rgb = await centre('<Material/>');
		rgb.forEach((c, k) => expect(Math.abs(c - expected[k])).toBeLessThanOrEqual(1));
	});

	it('reach the canvas as written through PointPropertiesMaterial', async () => {
		const rgb = await centre(
			`<Material/><PointProperties pointSizeScaleFactor='5' pointSizeMaxValue='5'/>`,
		);
		rgb.forEach((c, k) => expect(Math.abs(c - expected[k])).toBeLessThanOrEqual(1));
	});
});
