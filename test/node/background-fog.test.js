// Background and Fog (19775-1, 24.4): the result's background colour and gradient
// texture, and three.js fogs that match X3D's at the visibility range.
import { describe, expect, it } from 'vitest';
import {
	Color,
	EquirectangularReflectionMapping,
	Fog,
	FogExp2,
	Group,
	Scene,
	SRGBColorSpace,
} from 'three';
import { X3DLoader, defineNode } from '@pointprops/x3d-loader';

/** Loads a scene; `shared` is the build's result lists (fogs are not in the load result yet). */
async function load(body, url = 'background.x3d') {
	let shared;
	const probe = {
		type: defineNode('SharedProbe', { component: 'Test' }),
		afterBuild: (context) => void (shared = context.shared),
	};
	const result = await new X3DLoader()
		.register(probe)
		.parse(`<X3D version='4.0'><Scene>${body}</Scene></X3D>`, '', url);
	return { ...result, shared };
}

const firstFog = (result) => result.shared.fogs[0];

const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/** The texture's sRGB colour (0..255) at a polar angle from the zenith (rows run nadir → zenith). */
function colorAt(texture, fromZenith) {
	const { data, width, height } = texture.image;
	const row = Math.min(height - 1, Math.floor((1 - fromZenith / Math.PI) * height));
	const i = row * width * 4;
	return [data[i], data[i + 1], data[i + 2]];
}

describe('Background', () => {
	it('gives the first skyColor as a linear colour, and no texture for one colour', async () => {
		const { background, warnings } = await load(`<Background skyColor='0.2 0.4 0.6'/>`);
		expect(warnings).toEqual([]);
		expect(background.color.r).toBeCloseTo(linear(0.2), 6);
		expect(background.color.g).toBeCloseTo(linear(0.4), 6);
		expect(background.color.b).toBeCloseTo(linear(0.6), 6);
		expect(background.texture).toBe(null);
		expect(background).toMatchObject({ skyAngle: [], groundColor: [], transparency: 0 });
		expect(background.skyColor.map((v) => Math.round(v * 10) / 10)).toEqual([0.2, 0.4, 0.6]);
	});

	it('defaults to black, and uses the first Background of the file', async () => {
		const { background } = await load(`<Group><Background/></Group><Background skyColor='1 1 1'/>`);
		expect(background.color.toArray()).toEqual([0, 0, 0]);
	});

	it('draws sky and ground gradients into an equirectangular texture', async () => {
		const { background } = await load(
			`<Background skyColor='0 0 1 1 1 1' skyAngle='1.5707963'
				groundColor='0 1 0 1 0 0' groundAngle='1'/>`,
		);
		const texture = background.texture;
		expect(texture.mapping).toBe(EquirectangularReflectionMapping);
		expect(texture.colorSpace).toBe(SRGBColorSpace);
		// Rows are 0.7° apart: a row's centre is within 1/255 of the colour at the angle asked.
		const near = (got, expected) =>
			got.forEach((v, i) => expect(Math.abs(v - expected[i])).toBeLessThanOrEqual(2));
		near(colorAt(texture, 0), [0, 0, 255]); // zenith: skyColor[0]
		// Half-way to skyAngle[0]: half-way between the sky colours (in sRGB, as in the file).
		near(colorAt(texture, Math.PI / 4), [127.5, 127.5, 255]);
		near(colorAt(texture, Math.PI), [0, 255, 0]); // nadir: groundColor[0]
		near(colorAt(texture, Math.PI - 0.5), [127.5, 127.5, 0]); // half-way to groundAngle 1
		// Between the ground's last angle and the horizon, the sky's last colour shows.
		expect(colorAt(texture, Math.PI - 1.3)).toEqual([255, 255, 255]);
	});

	it('warns when angle and colour counts disagree, and when angles decrease', async () => {
		const { background, warnings } = await load(
			`<Background skyColor='0 0 0 1 1 1 0 1 0' skyAngle='1'/><Background skyColor='0 0 0 1 1 1 1 0 0' skyAngle='1 0.5'/>`,
		);
		expect(background.texture).not.toBe(null);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(/field skyAngle: 1 skyAngle values need 2 skyColor values, not 3/),
			expect.stringMatching(/field skyAngle: skyAngle must increase/),
		]);
	});

	it('warns that image backgrounds need all six images', async () => {
		const { background, warnings } = await load(`<Background frontUrl='"front.png"'/>`);
		expect(background.texture).toBe(null);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/field backUrl: background images need all six .*\(1 given\); sky colours used/,
			),
		]);
	});
});

describe('Fog', () => {
	it('makes LINEAR fog a three.js Fog from 0 to visibilityRange, in linear colour', async () => {
		const result = await load(`<Fog DEF='haze' color='0.5 0.5 0.5' visibilityRange='80'/>`);
		expect(result.warnings).toEqual([]);
		const { fog, fogType, visibilityRange } = firstFog(result);
		expect([fogType, visibilityRange]).toEqual(['LINEAR', 80]);
		expect(fog).toBeInstanceOf(Fog);
		expect([fog.near, fog.far]).toEqual([0, 80]);
		expect(fog.color.r).toBeCloseTo(linear(0.5), 6);
		expect(fog.name).toBe('haze');
	});

	it('makes EXPONENTIAL fog a FogExp2 that leaves 1/256 of the colour at visibilityRange', async () => {
		const result = await load(`<Fog fogType='EXPONENTIAL' visibilityRange='50'/>`);
		const { fog } = firstFog(result);
		expect(fog).toBeInstanceOf(FogExp2);
		// three.js: visibility = exp(−(density·d)²)
		expect(Math.exp(-((fog.density * 50) ** 2))).toBeCloseTo(1 / 256, 10);
	});

	it('gives no fog for visibilityRange 0, and warns for an unknown fogType', async () => {
		const result = await load(`<Fog fogType='FOGGY' visibilityRange='0'/>`);
		expect(firstFog(result).fog).toBe(null);
		expect(result.warnings.map(String)).toEqual([
			expect.stringMatching(/field fogType: fogType "FOGGY" is not LINEAR or EXPONENTIAL/),
		]);
	});
});

// three.js draws background and fog only of the scene given to renderer.render():
// the README's `scene.add(result.scene)` must not lose them.
describe('Background and Fog in the app’s scene', () => {
	const body = `<Background skyColor='0.2 0.4 0.6'/><Fog visibilityRange='50' color='1 0 0'/>`;

	it('pass on to the Scene result.scene is added to, and back when removed', async () => {
		const result = await load(body);
		const scene = new Scene();
		scene.add(result.scene);
		expect(scene.background).toBe(result.scene.background);
		expect(scene.background.isColor).toBe(true);
		expect(scene.fog).toBe(result.fog);
		scene.remove(result.scene);
		expect(scene.background).toBe(null);
		expect(scene.fog).toBe(null);
	});

	it('pass on through a group already in the scene', async () => {
		const result = await load(body);
		const scene = new Scene();
		const group = new Group();
		scene.add(group);
		group.add(result.scene);
		expect(scene.background).toBe(result.scene.background);
		expect(scene.fog).toBe(result.fog);
	});

	it("leave the app's own background and fog alone; applyEnvironment overrides them", async () => {
		const result = await load(body);
		const scene = new Scene();
		const own = new Color(0x123456);
		const ownFog = new Fog(0x00ff00, 1, 2);
		scene.background = own;
		scene.fog = ownFog;
		scene.add(result.scene);
		expect(scene.background).toBe(own);
		expect(scene.fog).toBe(ownFog);
		scene.remove(result.scene);
		expect(scene.background).toBe(own);
		expect(scene.fog).toBe(ownFog);
		expect(result.applyEnvironment(scene)).toBe(scene);
		expect(scene.background).toBe(result.scene.background);
		expect(scene.fog).toBe(result.fog);
	});

	it('pass on nothing for a scene without Background and Fog, or a fully transparent Background', async () => {
		for (const text of ['', `<Background skyColor='1 0 0' transparency='1'/>`]) {
			const result = await load(text);
			const scene = new Scene();
			scene.add(result.scene);
			expect(scene.background).toBe(null);
			expect(scene.fog).toBe(null);
		}
	});
});
