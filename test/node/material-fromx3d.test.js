// PointPropertiesMaterial.fromX3D: the loader's contract, X3D defaults and the
// legacy inputs real files carry.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Color, DataTexture, SRGBColorSpace } from 'three';
import { PointPropertiesMaterial } from '@pointprops/pointprops-material';

const srgb = (r, g, b) => new Color().setRGB(r, g, b, SRGBColorSpace);
const sizeFields = (m) => [
	m.pointSizeScaleFactor,
	m.pointSizeMinValue,
	m.pointSizeMaxValue,
	...m.attenuation.toArray(),
];

let warn;
beforeEach(() => {
	warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
});
afterEach(() => warn.mockRestore());

describe('PointProperties fields', () => {
	it('take X3D defaults when pointProperties is null or fields are missing', () => {
		expect(sizeFields(PointPropertiesMaterial.fromX3D(null, null, null))).toEqual([
			1, 1, 1, 1, 0, 0,
		]);
		const partial = PointPropertiesMaterial.fromX3D({ pointSizeMaxValue: 9 }, null, null);
		expect(sizeFields(partial)).toEqual([1, 1, 9, 1, 0, 0]);
		expect(partial.colorMode).toBe('TEXTURE_AND_POINT_COLOR');
	});

	it('are read from numbers and arrays as given', () => {
		const material = PointPropertiesMaterial.fromX3D(
			{
				pointSizeScaleFactor: 100,
				pointSizeMinValue: 1,
				pointSizeMaxValue: 100,
				attenuation: [1, 1, 0],
			},
			null,
			null,
		);
		expect(sizeFields(material)).toEqual([100, 1, 100, 1, 1, 0]);
	});

	it('accept lower-case HTML attribute names and attribute strings', () => {
		const material = PointPropertiesMaterial.fromX3D(
			{
				pointsizescalefactor: '20',
				pointsizeminvalue: '2',
				pointsizemaxvalue: '30',
				attenuation: '1 0 0.01',
				colormode: 'point_color',
			},
			null,
			null,
		);
		expect(sizeFields(material)).toEqual([20, 2, 30, 1, 0, 0.01]);
		expect(material.colorMode).toBe('POINT_COLOR');
	});

	it('read the draft name pointSizeAttenuation as another name for attenuation, when that is absent', () => {
		// The loader's core resolves the draft's MFFloat rule (core-parse.test.js); here it is a pass.
		const attenuation = (fields) =>
			PointPropertiesMaterial.fromX3D(fields, null, null).attenuation.toArray();
		expect(attenuation({ pointSizeAttenuation: [1, 0, 0.01] })).toEqual([1, 0, 0.01]);
		expect(attenuation({ pointsizeattenuation: '1 0.5 0' })).toEqual([1, 0.5, 0]);
		expect(attenuation({ attenuation: [3, 2, 1], pointsizeattenuation: [9, 0, 0] })).toEqual([
			3, 2, 1,
		]);
		// No "default means unset" guess: a given attenuation wins, whatever its value.
		expect(attenuation({ attenuation: [1, 0, 0], pointSizeAttenuation: [1, 0, 0.01] })).toEqual([
			1, 0, 0,
		]);
		expect(warn).not.toHaveBeenCalled();
		expect(attenuation({ pointSizeAttenuation: [2] })).toEqual([1, 0, 0]);
		expect(warn).toHaveBeenCalledTimes(1);
	});

	it('keep out-of-range values for the shader to handle (negative attenuation, min > max)', () => {
		const material = PointPropertiesMaterial.fromX3D(
			{ pointSizeMinValue: 20, pointSizeMaxValue: 8, attenuation: [-1, 0, 0] },
			null,
			null,
		);
		expect(sizeFields(material)).toEqual([1, 20, 8, -1, 0, 0]);
	});

	it('warn and use the default for values that are not numbers or unknown colour modes', () => {
		const material = PointPropertiesMaterial.fromX3D(
			{ pointSizeScaleFactor: 'big', attenuation: [1, 2], colorMode: 'BOTH' },
			null,
			null,
		);
		expect(sizeFields(material)).toEqual([1, 1, 1, 1, 0, 0]);
		expect(material.colorMode).toBe('TEXTURE_AND_POINT_COLOR');
		expect(warn).toHaveBeenCalledTimes(3);
		expect(warn.mock.calls.map((c) => c[0]).join('\n')).toMatch(
			/pointSizeScaleFactor.*\n.*attenuation.*\n.*colorMode/,
		);
	});

	it('let options override colorMode and choose the additive rule', () => {
		const material = PointPropertiesMaterial.fromX3D(
			{ colorMode: 'POINT_COLOR' },
			null,
			new DataTexture(),
			{
				colorMode: 'TEXTURE_AND_POINT_COLOR',
				additiveColorMode: true,
			},
		);
		expect(material.defines.POINT_COLOR_MODE).toBe('3');
	});
});

describe('materials', () => {
	it('no Material: unlit white, or the vertex colours', () => {
		const material = PointPropertiesMaterial.fromX3D(null, null, null, { vertexColors: true });
		expect(material.lighting).toBe('unlit');
		expect(material.emissive.getHex()).toBe(0xffffff);
		expect(material.vertexColors).toBe(true);
	});

	it('Material: sRGB colours converted to linear; unlit without normals (X3D 4)', () => {
		const material = PointPropertiesMaterial.fromX3D(
			null,
			{
				type: 'Material',
				diffuseColor: [1, 0.5, 0],
				emissiveColor: [0.2, 0.4, 0.6],
				specularColor: [0.5, 0.5, 0.5],
				shininess: 0.7,
				ambientIntensity: 0.1,
				transparency: 0.25,
			},
			null,
		);
		expect(material.lighting).toBe('unlit');
		expect(material.color.equals(srgb(1, 0.5, 0))).toBe(true);
		expect(material.emissive.equals(srgb(0.2, 0.4, 0.6))).toBe(true);
		expect(material.specular.equals(srgb(0.5, 0.5, 0.5))).toBe(true);
		expect([material.shininess, material.ambientIntensity, material.opacity]).toEqual([
			0.7, 0.1, 0.75,
		]);
		expect(material.transparent).toBe(true);
	});

	it("Material defaults are X3D's, with lower-case names and strings accepted", () => {
		const defaults = PointPropertiesMaterial.fromX3D(null, { type: 'Material' }, null);
		expect(defaults.color.equals(srgb(0.8, 0.8, 0.8))).toBe(true);
		expect(defaults.emissive.getHex()).toBe(0);
		expect([defaults.shininess, defaults.ambientIntensity, defaults.opacity]).toEqual([
			0.2, 0.2, 1,
		]);
		expect(defaults.transparent).toBe(false);
		const html = PointPropertiesMaterial.fromX3D(
			null,
			{ diffusecolor: '1 0 0', shininess: '0' },
			null,
		);
		expect(html.color.getHex()).toBe(0xff0000);
		expect(html.shininess).toBe(0);
	});

	it('lighting: normals when the geometry has them, sphere on request, never normals without', () => {
		const lit = (options) =>
			PointPropertiesMaterial.fromX3D(null, { type: 'Material' }, null, options).lighting;
		expect(lit({ normals: true })).toBe('normals');
		expect(lit({ lighting: 'sphere' })).toBe('sphere');
		expect(lit({ normals: true, lighting: 'unlit' })).toBe('unlit');
		expect(lit({ lighting: 'normals' })).toBe('unlit');
		expect(warn).toHaveBeenCalledWith(expect.stringMatching(/needs a normal per point/));
	});

	it('UnlitMaterial: always unlit, emissiveColor default 1 1 1', () => {
		const material = PointPropertiesMaterial.fromX3D(
			null,
			{ type: 'UnlitMaterial', transparency: 0.5 },
			null,
			{
				lighting: 'sphere',
				normals: true,
			},
		);
		expect(material.lighting).toBe('unlit');
		expect(material.emissive.getHex()).toBe(0xffffff);
		expect(material.opacity).toBe(0.5);
		const red = PointPropertiesMaterial.fromX3D(
			null,
			{ type: 'unlitmaterial', emissivecolor: [1, 0, 0] },
			null,
		);
		expect(red.emissive.getHex()).toBe(0xff0000);
	});
});

describe('textures and transparency', () => {
	it('a texture is the sprite, alpha-tested at 0.5 like X3DOM', () => {
		const texture = new DataTexture();
		const material = PointPropertiesMaterial.fromX3D(null, null, texture);
		expect(material.map).toBe(texture);
		expect(material.alphaTest).toBe(0.5);
		expect(material.transparent).toBe(false);
	});

	it('transparency or RGBA vertex colours blend instead', () => {
		const material = PointPropertiesMaterial.fromX3D(null, null, new DataTexture(), {
			vertexColors: true,
			vertexAlpha: true,
		});
		expect(material.transparent).toBe(true);
		expect(material.alphaTest).toBe(0);
	});

	it('passes shape, depth and the vertex colour space through', () => {
		const material = PointPropertiesMaterial.fromX3D(null, null, null, {
			shape: 'round',
			depth: 'sphere',
			vertexColors: true,
			vertexColorSpace: 'srgb',
		});
		expect([material.shape, material.depth, material.vertexColorSpace]).toEqual([
			'round',
			'sphere',
			'srgb',
		]);
		expect(material.defines).toHaveProperty('USE_SRGB_VERTEX_COLORS');
	});
});
