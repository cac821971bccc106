// X3D's lighting equation in a real browser, against a float64 reference
// (test/support/x3d-lighting.js): a 10 m quad at z = 0 fills the 64×64 view from
// 0 0 10 (fieldOfView π/4), so every pixel's surface point is known; each pixel is
// compared with the reference, within 2/255 per channel (8-bit rounding plus float32
// shading). Pixels within 0.02 m of a point light's radius are left out: the
// light is cut there, and float32 puts the cut a fraction of a pixel either way.
// Both colour models: 'x3d' (the default: lit in sRGB) and 'linear'.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { srgbToLinear, toCanvas, x3dLighting } from '../support/x3d-lighting.js';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const SIZE = 64;
const TOLERANCE = 2;
const TAN = Math.tan(Math.PI / 8);

const MATERIAL = {
	diffuse: [0.8, 0.6, 0.4],
	specular: [0.5, 0.5, 0.3],
	emissive: [0.05, 0, 0.1],
	shininess: 0.2,
	ambientIntensity: 0.3,
};

const scene = (lights, material = MATERIAL) => `<X3D version='4.0'><Scene>
	<NavigationInfo headlight='false'/>
	<Viewpoint position='0 0 10'/>
	<Shape><Appearance><Material diffuseColor='${material.diffuse.join(' ')}' specularColor='${material.specular.join(' ')}'
		emissiveColor='${material.emissive.join(' ')}' shininess='${material.shininess}' ambientIntensity='${material.ambientIntensity}'/></Appearance>
		<IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='-5 -5 0 5 -5 0 5 5 0 -5 5 0'/></IndexedFaceSet></Shape>
	${lights}
</Scene></X3D>`;

/** The eye-space surface point under pixel (i, j), top row first. */
function surfaceAt(i, j) {
	const x = (((i + 0.5) / SIZE) * 2 - 1) * TAN;
	const y = (1 - ((j + 0.5) / SIZE) * 2) * TAN;
	const P = [10 * x, 10 * y, -10];
	const distance = Math.hypot(...P);
	return { P, N: [0, 0, 1], V: P.map((c) => -c / distance) };
}

const eye = ([x, y, z]) => [x, y, z - 10];
const working = (rgb, space) => (space === 'linear' ? rgb.map(srgbToLinear) : rgb);
const materialIn = (space, m = MATERIAL) => ({
	...m,
	diffuse: working(m.diffuse, space),
	specular: working(m.specular, space),
	emissive: working(m.emissive, space),
});

/**
 * Renders `lights` (X3D text) and compares every pixel with the reference for
 * `reference` (lights in eye space, colours as X3D writes them).
 * @returns {{ compared: number, worst: number }}
 */
async function compare(lights, reference, { space = 'srgb', skip = () => false } = {}) {
	const options = { colorModel: space === 'srgb' ? 'x3d' : 'linear' };
	const { image, warnings } = await harness.call('renderStill', scene(lights), {
		size: SIZE,
		options,
	});
	expect(warnings).toEqual([]);
	const pixels = new Pixels(image);
	const inSpace = reference.map((light) => ({ ...light, color: working(light.color, space) }));
	let worst = 0;
	let compared = 0;
	const misses = [];
	for (let j = 0; j < SIZE; j++) {
		for (let i = 0; i < SIZE; i++) {
			const surface = surfaceAt(i, j);
			if (skip(surface)) continue;
			const want = toCanvas(x3dLighting(surface, materialIn(space), inSpace), space);
			const got = pixels.at(i, j).slice(0, 3);
			const error = Math.max(...got.map((g, k) => Math.abs(g - want[k])));
			worst = Math.max(worst, error);
			compared++;
			if (error > TOLERANCE && misses.length < 5) misses.push(`(${i}, ${j}): ${got} vs ${want}`);
		}
	}
	expect(misses, `worst ${worst}/255`).toEqual([]);
	return { compared, worst };
}

const nearRadius = (position, radius) => (surface) =>
	Math.abs(Math.hypot(...surface.P.map((c, k) => c - position[k])) - radius) < 0.02;

for (const space of ['srgb', 'linear']) {
	describe(`X3D's lighting equation, ${space === 'srgb' ? "colorModel 'x3d' (lit in sRGB)" : "colorModel 'linear'"}`, () => {
		it('DirectionalLight: diffuse, specular without normalisation, ambient term, emissive', async () => {
			const direction = [0.3, -0.4, -0.866];
			const { compared } = await compare(
				`<DirectionalLight direction='${direction.join(' ')}' color='1 0.9 0.7' intensity='0.8' ambientIntensity='0.4'/>`,
				[
					{
						type: 'directional',
						direction,
						color: [1, 0.9, 0.7],
						intensity: 0.8,
						ambientIntensity: 0.4,
					},
				],
				{ space },
			);
			expect(compared).toBe(SIZE * SIZE);
		});

		it('PointLight: 1 / max(a + b·d + c·d², 1) inside the radius, nothing beyond', async () => {
			const location = [0.5, 0.3, 2];
			const { compared } = await compare(
				`<PointLight location='${location.join(' ')}' attenuation='0.5 0.2 0.1' radius='3.5' intensity='1.5' ambientIntensity='0.2'/>`,
				[
					{
						type: 'point',
						position: eye(location),
						attenuation: [0.5, 0.2, 0.1],
						radius: 3.5,
						color: [1, 1, 1],
						intensity: 1.5,
						ambientIntensity: 0.2,
					},
				],
				{ space, skip: nearRadius(eye(location), 3.5) },
			);
			expect(compared).toBeGreaterThan(SIZE * SIZE * 0.9);
		});

		it('SpotLight: linear in the angle between beamWidth and cutOffAngle', async () => {
			const location = [-0.5, 0, 3];
			const direction = [0.2, 0, -1];
			const { compared } = await compare(
				`<SpotLight location='${location.join(' ')}' direction='${direction.join(' ')}' beamWidth='0.2' cutOffAngle='0.6' attenuation='1 0 0.05' radius='100' color='0.9 1 0.8'/>`,
				[
					{
						type: 'spot',
						position: eye(location),
						direction,
						beamWidth: 0.2,
						cutOffAngle: 0.6,
						attenuation: [1, 0, 0.05],
						radius: 100,
						color: [0.9, 1, 0.8],
						intensity: 1,
					},
				],
				{ space },
			);
			expect(compared).toBe(SIZE * SIZE);
		});

		it('a scaled Transform: distances and radius in the light’s coordinates', async () => {
			// The light at local 0 0 1 inside scale 2: world z = 2, radius 2 local = 4 m.
			const { compared } = await compare(
				`<Transform scale='2 2 2'><PointLight location='0 0 1' radius='2' attenuation='0 1 0'/></Transform>`,
				[
					{
						type: 'point',
						position: eye([0, 0, 2]),
						attenuation: [0, 0.5, 0],
						radius: 4,
						color: [1, 1, 1],
						intensity: 1,
					},
				],
				{ space, skip: nearRadius(eye([0, 0, 2]), 4) },
			);
			expect(compared).toBeGreaterThan(SIZE * SIZE * 0.9);
		});
	});
}
