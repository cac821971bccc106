// DirectionalLight, PointLight, SpotLight → three.js lights (19775-1, 17.4):
// intensity in three.js's physical units (X3D i → i·π), sRGB colours to linear,
// direction through parent transforms, attenuation and cone, ambient terms.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';

const load = (body, url = 'lights.x3d') =>
	new X3DLoader().parse(`<X3D version='4.0'><Scene>${body}</Scene></X3D>`, '', url);

/** The sRGB transfer function's inverse, in float64 (IEC 61966-2-1). */
const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

const worldDirection = (light) => {
	light.parent.updateMatrixWorld(true);
	const from = light.getWorldPosition(new Vector3());
	return light.target.getWorldPosition(new Vector3()).sub(from).normalize().toArray();
};

describe('DirectionalLight', () => {
	it('gets intensity·π, the linear colour and X3D defaults', async () => {
		const { lights, warnings, scene } = await load(
			`<DirectionalLight DEF='sun' intensity='0.5' color='0.5 0.25 1'/>`,
		);
		expect(warnings).toEqual([]);
		const [light] = lights;
		expect(light.isDirectionalLight).toBe(true);
		expect(light.name).toBe('sun');
		expect(light.intensity).toBeCloseTo(0.5 * Math.PI, 12);
		expect(light.color.r).toBeCloseTo(linear(0.5), 6);
		expect(light.color.g).toBeCloseTo(linear(0.25), 6);
		expect(light.color.b).toBeCloseTo(1, 6);
		expect(light.visible).toBe(true);
		expect(light.parent.parent).toBe(null); // at the root, added to the scene
		expect(scene.getObjectByName('sun')).toBe(light);
		expect(worldDirection(light).map((v) => v + 0)).toEqual([0, 0, -1]); // default direction 0 0 −1
	});

	it('turns with its parent Transform (the target is a child at direction)', async () => {
		const { lights } = await load(
			`<Transform rotation='0 0 1 1.5707963267948966' translation='5 5 5'>
				<DirectionalLight direction='1 0 0' global='true'/>
			</Transform>`,
		);
		const direction = worldDirection(lights[0]);
		expect(direction[0]).toBeCloseTo(0, 12);
		expect(direction[1]).toBeCloseTo(1, 12);
		expect(direction[2]).toBeCloseTo(0, 12);
		expect(lights[0].target.parent).toBe(lights[0]);
	});

	it('is invisible when on is FALSE', async () => {
		const { lights } = await load(`<DirectionalLight on='false'/>`);
		expect(lights[0].visible).toBe(false);
	});

	it('warns once per scene that scoped lights below the root light everything', async () => {
		const { warnings } = await load(
			`<DirectionalLight/>
			<Transform DEF='arm'><DirectionalLight/><DirectionalLight/></Transform>
			<Transform><PointLight global='false'/></Transform>`,
		);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/lights\.x3d:2:\d+: DirectionalLight.* field global: global FALSE scopes this light to Transform "arm"/,
			),
		]);
	});

	it('joins the light list once per USE, each copy with its own target', async () => {
		const { lights, scene } = await load(
			`<Transform DEF='lamp' rotation='0 1 0 1.5707963267948966'><DirectionalLight global='true'/></Transform>
			<Transform translation='10 0 0'><Transform USE='lamp'/></Transform>`,
		);
		const directional = lights.filter((light) => light.isDirectionalLight);
		expect(directional.length).toBe(2);
		expect(directional[0]).not.toBe(directional[1]);
		scene.updateMatrixWorld(true);
		for (const light of directional) {
			expect(light.target.parent).toBe(light);
			const direction = worldDirection(light); // −Z turned 90° about +Y: −X
			expect(direction[0]).toBeCloseTo(-1, 12);
		}
	});
});

describe('PointLight and SpotLight', () => {
	it('map attenuation a b c to decay and intensity, and radius to distance', async () => {
		const { lights, warnings } = await load(
			`<PointLight location='1 2 3' radius='40'/>
			<PointLight attenuation='0 0 2'/>
			<PointLight attenuation='1 0.5 0'/>
			<PointLight attenuation='3 0 0'/>`,
		);
		expect(warnings).toEqual([]);
		const summary = lights.map((light) => [light.decay, light.intensity / Math.PI, light.distance]);
		expect(summary[0]).toEqual([0, 1, 40]); // 1 0 0: no falloff inside the radius
		expect(summary[1][0]).toBe(2); // 1 / (c·d²) = (1/c) · 1/d²
		expect(summary[1][1]).toBeCloseTo(0.5, 12);
		expect(summary[1][2]).toBe(100); // X3D's default radius
		expect(summary[2][0]).toBe(1);
		expect(summary[2][1]).toBeCloseTo(2, 12);
		expect(summary[3][1]).toBeCloseTo(1 / 3, 12);
		expect(lights[0].position.toArray()).toEqual([1, 2, 3]);
	});

	it('turns radius 0 off, with a warning (three.js would light without limit)', async () => {
		const { lights, warnings } = await load(`<PointLight radius='0'/>`);
		expect(lights[0].visible).toBe(false);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(/field radius: radius 0 lights nothing/),
		]);
	});

	it('gives SpotLights angle = cutOffAngle and penumbra = (cutOffAngle − beamWidth) / cutOffAngle', async () => {
		const { lights } = await load(
			`<SpotLight location='0 5 0' direction='0 -1 0' cutOffAngle='0.8' beamWidth='0.2'/>
			<SpotLight/>
			<SpotLight cutOffAngle='0.5' beamWidth='0.7'/>`,
		);
		const [spot, defaults, hard] = lights;
		expect(spot.isSpotLight).toBe(true);
		expect(spot.angle).toBeCloseTo(0.8, 7);
		expect(spot.penumbra).toBeCloseTo(0.75, 6);
		expect(worldDirection(spot).map((v) => v + 0)).toEqual([0, -1, 0]);
		// X3D 4 defaults: beamWidth π/4, cutOffAngle π/2.
		expect(defaults.angle).toBeCloseTo(Math.PI / 2, 6);
		expect(defaults.penumbra).toBeCloseTo(0.5, 6);
		expect(hard.penumbra).toBe(0); // beamWidth beyond the cut-off: a hard edge
	});
});

describe('ambient terms', () => {
	it('add one AmbientLight: π · Σ ambientIntensity · colour of lights that are on · Material ambientIntensity', async () => {
		const { lights } = await load(
			`<DirectionalLight ambientIntensity='0.5' color='1 0.5 0'/>
			<PointLight ambientIntensity='0.25' color='0 0 1'/>
			<DirectionalLight ambientIntensity='1' on='false'/>
			<Shape><Appearance><Material ambientIntensity='0.4'/></Appearance></Shape>`,
		);
		const ambient = lights.filter((light) => light.isAmbientLight);
		expect(ambient.length).toBe(1);
		const [light] = ambient;
		const expected = [0.5 * 1, 0.5 * linear(0.5), 0.25 * 1].map((v) => v * 0.4 * Math.PI);
		const got = [light.color.r, light.color.g, light.color.b].map((c) => c * light.intensity);
		for (let i = 0; i < 3; i++) expect(got[i]).toBeCloseTo(expected[i], 6);
		expect(light.parent.type).toBe('Scene');
	});

	it('adds none when no light has an ambient intensity', async () => {
		const { lights } = await load(`<DirectionalLight/>`);
		expect(lights.some((light) => light.isAmbientLight)).toBe(false);
	});
});
