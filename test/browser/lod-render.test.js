// LOD in a real renderer: three.js calls the LOD's update(camera) before each
// frame, so a Viewpoint animated away from the LOD sees level 0 up close and
// level 1 past the range, with nothing set by hand between the frames.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const unlitBox = (rgb, size) =>
	`<Shape><Appearance><UnlitMaterial emissiveColor='${rgb}'/></Appearance><Box size='${size} ${size} ${size}'/></Shape>`;

// The Viewpoint goes from 5 to 50 m away in 1 s; the range is 20 m.
const scene = `<X3D version='4.0'><Scene>
	<Viewpoint DEF='V' position='0 0 5' farDistance='1000'/>
	<LOD center='0 0 0' range='20'>${unlitBox('1 0 0', 1)}${unlitBox('0 1 0', 8)}</LOD>
	<TimeSensor DEF='T' cycleInterval='1' loop='true'/>
	<PositionInterpolator DEF='P' key='0 1' keyValue='0 0 5 0 0 50'/>
	<ROUTE fromNode='T' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
	<ROUTE fromNode='P' fromField='value_changed' toNode='V' toField='set_position'/>
</Scene></X3D>`;

describe('LOD in the browser', () => {
	it('switches level per frame from the camera', async () => {
		const { images, warnings } = await harness.call('renderAnimated', scene, [0, 0.2, 0.5, 0.9]);
		expect(warnings).toEqual([]);
		// Distances 5, 14, 27.5, 45.5 m: red, red, green, green at the centre.
		const centres = images.map((image) => new Pixels(image).at(32, 32).slice(0, 3));
		expect(centres).toEqual([
			[255, 0, 0],
			[255, 0, 0],
			[0, 255, 0],
			[0, 255, 0],
		]);
	});
});
