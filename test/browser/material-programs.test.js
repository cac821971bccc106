// What three.js really compiles: each feature's code is in the program only when
// the feature is on (read from the source after the preprocessor, and from the
// attributes and uniforms the GLSL compiler kept active), and materials with the
// same features share one program.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/material.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const camera = { type: 'orthographic', left: 0, right: 32, top: 32, bottom: 0, near: -10, far: 10 };
const sceneLights = {
	lights: [
		{ color: 0xffffff, intensity: 1, position: [0, 0, 1] },
		{ color: 0xff0000, intensity: 1, position: [1, 0, 1] },
		{ color: 0x00ff00, intensity: 1, position: [0, 1, 1] },
	],
	ambientLight: { color: 0xffffff, intensity: 0.2 },
};
const texture = { width: 1, height: 1, data: [255, 255, 255, 255] };

function scene(material, vertex = {}) {
	return {
		width: 32,
		height: 32,
		camera,
		...sceneLights,
		clouds: [
			{
				positions: [16, 16, 0],
				colors: vertex.color,
				colorItemSize: vertex.color?.length,
				normals: vertex.normal,
				material: {
					pointSizeScaleFactor: 4,
					pointSizeMaxValue: 4,
					vertexColors: !!vertex.color,
					...material,
				},
			},
		],
	};
}

/** The program each scene's single material was drawn with. */
async function compiled(...scenes) {
	const report = await harness.call('programs', scenes);
	expect(harness.errors).toEqual([]);
	return report.materialPrograms.map(([index]) => {
		expect(index).toBeGreaterThanOrEqual(0);
		return report.programs[index];
	});
}

const LIGHTING_CODE = /directionalLights|ambientLightColor|directionalLighting|specularFactor/;
const COLOR_ATTRIBUTE = /\b(in|attribute)\s+vec[34]\s+color\b/;

describe('a material with every feature off', () => {
	it('has no lighting code, sampler, discard or colour attribute, even in a lit scene', async () => {
		const [program] = await compiled(scene({}));
		expect(program.attributes).toEqual(['position']);
		expect(program.vertex).not.toMatch(COLOR_ATTRIBUTE);
		expect(program.vertex).not.toMatch(LIGHTING_CODE);
		expect(program.fragment).not.toMatch(LIGHTING_CODE);
		expect(program.fragment).not.toMatch(/uniform\s+sampler2D|texture(2D)?\s*\(/);
		expect(program.fragment).not.toMatch(/\bdiscard\b/);
		expect(program.fragment).not.toMatch(/gl_FragDepth\s*=/);
		expect(program.uniforms).not.toContain('map');
		expect(program.uniforms.filter((name) => /Light/.test(name))).toEqual([]);
	});
});

describe('each feature brings its own code', () => {
	it('round: a discard', async () => {
		const [program] = await compiled(scene({ shape: 'round' }));
		expect(program.fragment).toMatch(/\bdiscard\b/);
		expect(program.fragment).not.toMatch(LIGHTING_CODE);
	});

	it('a map: the sampler; an alpha test: a discard', async () => {
		const [sprite, tested] = await compiled(
			scene({ map: texture }),
			scene({ map: texture, alphaTest: 0.5 }),
		);
		expect(sprite.fragment).toMatch(/uniform\s+sampler2D\s+map/);
		expect(sprite.uniforms).toContain('map');
		expect(sprite.fragment).not.toMatch(/\bdiscard\b/);
		expect(tested.fragment).toMatch(/\bdiscard\b/);
	});

	it('sphere lighting: the light loop in the fragment stage, for every light', async () => {
		const [program] = await compiled(scene({ lighting: 'sphere' }));
		expect(program.fragment).toMatch(LIGHTING_CODE);
		expect(program.vertex).not.toMatch(LIGHTING_CODE);
		for (const i of [0, 1, 2])
			expect(program.uniforms).toContain(`directionalLights[${i}].direction`);
		expect(program.uniforms).toContain('ambientLightColor');
		expect(program.attributes).not.toContain('normal');
	});

	it('point and spot lights: their loops only when the scene has them', async () => {
		const withLights = scene({ lighting: 'sphere' });
		withLights.lights = [
			...withLights.lights,
			{ type: 'point', color: 0xffffff, intensity: 1, position: [0, 0, 5] },
			{ type: 'spot', color: 0xffffff, intensity: 1, position: [0, 0, 5] },
		];
		const [directionalOnly, all] = await compiled(scene({ lighting: 'sphere' }), withLights);
		expect(directionalOnly.fragment).not.toMatch(/pointLights|spotLights/);
		expect(all.uniforms).toContain('pointLights[0].position');
		expect(all.uniforms).toContain('spotLights[0].coneCos');
	});

	it('normal lighting: the normal attribute and the light loop in the vertex stage', async () => {
		const [program] = await compiled(scene({ lighting: 'normals' }, { normal: [0, 0, 1] }));
		expect(program.attributes.sort()).toEqual(['normal', 'position']);
		expect(program.vertex).toMatch(LIGHTING_CODE);
		expect(program.fragment).not.toMatch(LIGHTING_CODE);
	});

	it('vertex colours: the colour attribute (vec4 for RGBA), decoded in the vertex stage when sRGB', async () => {
		const [rgb, rgba, srgb] = await compiled(
			scene({}, { color: [1, 0, 0] }),
			scene({}, { color: [1, 0, 0, 0.5] }),
			scene({ vertexColorSpace: 'srgb' }, { color: [1, 0, 0] }),
		);
		expect(rgb.attributes.sort()).toEqual(['color', 'position']);
		expect(rgb.vertex).toMatch(/\battribute\s+vec3\s+color\b/);
		expect(rgba.vertex).toMatch(/\battribute\s+vec4\s+color\b/);
		expect(rgb.vertex).not.toMatch(/x3dSRGBToLinear/);
		expect(srgb.vertex).toMatch(/x3dSRGBToLinear/);
	});

	it('sphere depth: a gl_FragDepth write', async () => {
		const [program] = await compiled(scene({ depth: 'sphere' }));
		expect(program.fragment).toMatch(/gl_FragDepth\s*=/);
	});
});

describe('program sharing', () => {
	it('materials with the same features share one program; other features get their own', async () => {
		const report = await harness.call('programs', [
			scene({ shape: 'round', emissive: 0xff0000, pointSizeScaleFactor: 3 }),
			scene({ shape: 'round', emissive: 0x00ff00, opacity: 0.5, attenuation: [0, 1, 0] }),
			scene({ shape: 'round', lighting: 'sphere' }),
		]);
		const [[a], [b], [c]] = report.materialPrograms;
		expect(a).toBe(b);
		expect(c).not.toBe(a);
		expect(report.programs[a].usedTimes).toBe(2);
		expect(report.newPrograms).toBe(2);
	});
});
