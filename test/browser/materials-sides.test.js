// Back faces in a real browser: TwoSidedMaterial's back colour and Appearance.backMaterial
// are what the camera sees from behind, the front material from the front.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

/** An unlit quad seen from +z (front) or −z (back). */
const scene = (appearance, fromBehind) => `<X3D><Scene>
<Viewpoint position='0 0 ${fromBehind ? -3 : 3}' orientation='0 1 0 ${fromBehind ? Math.PI : 0}'/>
<Shape><Appearance>${appearance}</Appearance>
<IndexedFaceSet solid='false' coordIndex='0 1 2 3 -1'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet></Shape>
</Scene></X3D>`;

async function centre(appearance, fromBehind) {
	const { image, warnings } = await harness.call('renderStill', scene(appearance, fromBehind), {
		size: 16,
	});
	expect(warnings).toEqual([]);
	return new Pixels(image).at(8, 8).slice(0, 3);
}

describe('back faces', () => {
	it("show TwoSidedMaterial's back colours from behind", async () => {
		// Emissive only (black diffuse): what reaches the canvas is the colour as written.
		const material = `<TwoSidedMaterial diffuseColor='0 0 0' emissiveColor='1 0 0' backDiffuseColor='0 0 0' backEmissiveColor='0 0 1' separateBackColor='true'/>`;
		expect(await centre(material, false)).toEqual([255, 0, 0]);
		expect(await centre(material, true)).toEqual([0, 0, 255]);
	});

	it('show Appearance.backMaterial from behind', async () => {
		const appearance = `<UnlitMaterial emissiveColor='0 1 0'/><UnlitMaterial containerField='backMaterial' emissiveColor='1 1 0'/>`;
		expect(await centre(appearance, false)).toEqual([0, 255, 0]);
		expect(await centre(appearance, true)).toEqual([255, 255, 0]);
	});
});
