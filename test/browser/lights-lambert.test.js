// X3D lights in a real browser: a Box under a DirectionalLight, PointLight or
// SpotLight from an X3D file shows the Lambert colour computed in float64 —
// linear albedo × linear light colour × intensity × N·L × falloff, encoded to
// sRGB — within 2/255. three.js's BRDF_Lambert is albedo/π, which the loader's
// intensity·π cancels; the Box's Material has no specular colour (X3D's default).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
// three.js's sRGBTransferOETF, then the 8-bit framebuffer.
const toSRGB8 = (c) =>
	Math.round(255 * (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055));

const DIFFUSE = [0.8, 0.6, 0.4];

/** A 2 m Box at the origin seen face-on from 0 0 10, lit by `lights` (X3D text). */
const scene = (lights) => `<X3D version='4.0'><Scene>
	<Viewpoint position='0 0 10'/>
	<Shape><Appearance><Material diffuseColor='${DIFFUSE.join(' ')}'/></Appearance><Box size='2 2 2'/></Shape>
	${lights}
</Scene></X3D>`;

/** sRGB bytes of the Box's front face for linear irradiance factors per channel (light colour × intensity × N·L × falloff). */
const expected = (factor) => DIFFUSE.map((d, i) => toSRGB8(toLinear(d) * factor[i]));

async function centre(lights) {
	const { image, warnings } = await harness.call('renderStill', scene(lights));
	expect(warnings).toEqual([]);
	return new Pixels(image).at(32, 32).slice(0, 3);
}

function expectClose(got, want) {
	for (let i = 0; i < 3; i++)
		expect(Math.abs(got[i] - want[i]), `channel ${i}: ${got} vs ${want}`).toBeLessThanOrEqual(2);
}

describe('X3D lights on a Box (Lambert, float64 reference)', () => {
	it('DirectionalLight head-on: albedo × intensity', async () => {
		expectClose(await centre(`<DirectionalLight intensity='0.8'/>`), expected([0.8, 0.8, 0.8]));
	});

	it('DirectionalLight at 60° with a coloured light: × light colour × cos 60°', async () => {
		const color = [1, 0.5, 0.25];
		const got = await centre(
			`<DirectionalLight color='${color.join(' ')}' direction='0 -0.8660254037844386 -0.5'/>`,
		);
		expectClose(got, expected(color.map((c) => toLinear(c) * 0.5)));
	});

	it('DirectionalLight turned by its parent Transform', async () => {
		const got = await centre(
			`<Transform rotation='1 0 0 -1.0471975511965976'><DirectionalLight global='true'/></Transform>`,
		);
		expectClose(got, expected([0.5, 0.5, 0.5])); // 0 0 −1 turned −60° about X: N·L = cos 60°
	});

	it('on FALSE gives black; ambientIntensity adds π·ambientIntensity·0.2 (Material ambientIntensity)', async () => {
		expectClose(await centre(`<DirectionalLight on='false'/>`), [0, 0, 0]);
		const got = await centre(`<DirectionalLight intensity='0.5' ambientIntensity='0.5'/>`);
		expectClose(got, expected([0.5 + 0.5 * 0.2, 0.5 + 0.5 * 0.2, 0.5 + 0.5 * 0.2]));
	});

	it('PointLight: attenuation 1 0 0 keeps full intensity up to three.js’s window at radius', async () => {
		// The face is at z = 1, the light at z = 3: d = 2; window (1 − (d/radius)⁴)² at radius 10.
		const window = (1 - (2 / 10) ** 4) ** 2;
		const got = await centre(`<PointLight location='0 0 3' radius='10' intensity='0.7'/>`);
		expectClose(got, expected([0.7 * window, 0.7 * window, 0.7 * window]));
	});

	it('PointLight: attenuation 0 0 0.5 falls off as 1 / (c·d²)', async () => {
		const window = (1 - (2 / 100) ** 4) ** 2;
		const factor = (1 / (0.5 * 2 * 2)) * window;
		const got = await centre(`<PointLight location='0 0 3' attenuation='0 0 0.5'/>`);
		expectClose(got, expected([factor, factor, factor]));
	});

	it('SpotLight: full inside its beam, nothing outside its cut-off', async () => {
		const inside = await centre(
			`<SpotLight location='0 0 3' direction='0 0 -1' beamWidth='0.3' cutOffAngle='0.5' radius='1000'/>`,
		);
		expectClose(inside, expected([1, 1, 1].map(() => (1 - (2 / 1000) ** 4) ** 2)));
		const outside = await centre(
			`<SpotLight location='0 0 3' direction='0 1 0' beamWidth='0.3' cutOffAngle='0.5'/>`,
		);
		expectClose(outside, [0, 0, 0]);
	});
});
