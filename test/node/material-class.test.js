// PointPropertiesMaterial's JavaScript side in Node: defaults, uniform proxies,
// define switching (and recompiling only when a feature really changes),
// program keys, copying, and the per-render device-range check.
import { describe, expect, it, vi } from 'vitest';
import { Color, SRGBColorSpace, Texture, Vector3 } from 'three';
import { PointPropertiesMaterial } from '@pointprops/pointprops-material';

const srgb = (r, g, b) => new Color().setRGB(r, g, b, SRGBColorSpace);

function fakeRenderer({ range = [1, 64], pixelRatio = 1, viewportHeight = 50 } = {}) {
	const gl = {
		ALIASED_POINT_SIZE_RANGE: 0x846d,
		getParameter: vi.fn(() => new Float32Array(range)),
	};
	return {
		gl,
		getContext: () => gl,
		getPixelRatio: () => pixelRatio,
		getCurrentViewport: (target) => target.set(0, 0, 2 * viewportHeight, viewportHeight),
	};
}

describe('PointPropertiesMaterial defaults', () => {
	it("are X3D's: size 1, attenuation 1 0 0, unlit white points, square, flat depth", () => {
		const material = new PointPropertiesMaterial();
		expect(material.isShaderMaterial).toBe(true);
		expect(material.type).toBe('PointPropertiesMaterial');
		expect([
			material.pointSizeScaleFactor,
			material.pointSizeMinValue,
			material.pointSizeMaxValue,
		]).toEqual([1, 1, 1]);
		expect(material.attenuation.toArray()).toEqual([1, 0, 0]);
		expect(material.colorMode).toBe('TEXTURE_AND_POINT_COLOR');
		expect([material.lighting, material.shape, material.depth]).toEqual([
			'unlit',
			'square',
			'flat',
		]);
		expect(material.emissive.equals(new Color(1, 1, 1))).toBe(true);
		expect(material.color.equals(srgb(0.8, 0.8, 0.8))).toBe(true);
		expect([material.shininess, material.ambientIntensity, material.opacity]).toEqual([
			0.2, 0.2, 1,
		]);
		expect(material.defines).toEqual({});
		expect(material.lights).toBe(false);
		expect(material.map).toBe(null);
	});

	it("are Material's for lit points: black emissive unless given", () => {
		expect(new PointPropertiesMaterial({ lighting: 'sphere' }).emissive.getHex()).toBe(0x000000);
		expect(
			new PointPropertiesMaterial({ lighting: 'sphere', emissive: 0x102030 }).emissive.getHex(),
		).toBe(0x102030);
	});
});

describe('properties proxy uniforms', () => {
	it('reads and writes numbers, colours (sRGB hex → linear) and the attenuation', () => {
		const material = new PointPropertiesMaterial({
			pointSizeScaleFactor: 10,
			attenuation: [1, 0.5, 0.25],
			color: 0xff8000,
			opacity: 0.5,
		});
		expect(material.uniforms.pointSizeScaleFactor.value).toBe(10);
		expect(material.uniforms.attenuation.value.toArray()).toEqual([1, 0.5, 0.25]);
		expect(material.uniforms.diffuse.value.equals(srgb(1, 128 / 255, 0))).toBe(true);
		expect(material.uniforms.opacity.value).toBe(0.5);
		material.pointSizeMaxValue = 40;
		material.shininess = 0;
		material.attenuation = new Vector3(0, 0, 1);
		material.specular = 'white';
		expect(material.uniforms.pointSizeMaxValue.value).toBe(40);
		expect(material.uniforms.shininess.value).toBe(0);
		expect(material.uniforms.attenuation.value.toArray()).toEqual([0, 0, 1]);
		expect(material.uniforms.specular.value.getHex()).toBe(0xffffff);
	});

	it('merges three.js light and fog uniforms', () => {
		const { uniforms } = new PointPropertiesMaterial();
		expect(uniforms.directionalLights).toBeDefined();
		expect(uniforms.ambientLightColor).toBeDefined();
		expect(uniforms.fogColor).toBeDefined();
	});
});

describe('features switch defines, and recompile only when they change', () => {
	const track = (material) => {
		let version = material.version;
		return () => {
			const changed = material.version !== version;
			version = material.version;
			return changed;
		};
	};

	it('the map: presence is a feature, swapping textures is not', () => {
		const material = new PointPropertiesMaterial();
		const changed = track(material);
		material.map = new Texture();
		expect(changed()).toBe(true);
		expect(material.defines).toEqual({ USE_POINT_MAP: '', POINT_COLOR_MODE: '2' });
		material.map = new Texture();
		expect(changed()).toBe(false);
		material.map = null;
		expect(changed()).toBe(true);
		expect(material.defines).toEqual({});
	});

	it('colorMode and additiveColorMode matter only with a map', () => {
		const material = new PointPropertiesMaterial();
		const changed = track(material);
		material.colorMode = 'POINT_COLOR';
		material.additiveColorMode = true;
		expect(changed()).toBe(false);
		material.map = new Texture();
		expect(material.defines.POINT_COLOR_MODE).toBe('0');
		material.colorMode = 'TEXTURE_COLOR';
		expect(material.defines.POINT_COLOR_MODE).toBe('1');
		material.colorMode = 'TEXTURE_AND_POINT_COLOR';
		expect(material.defines.POINT_COLOR_MODE).toBe('3'); // additive
		material.additiveColorMode = false;
		expect(material.defines.POINT_COLOR_MODE).toBe('2');
		expect(changed()).toBe(true);
		material.colorMode = 'TEXTURE_AND_POINT_COLOR';
		expect(changed()).toBe(false);
	});

	it('shape, lighting and depth', () => {
		const material = new PointPropertiesMaterial();
		const changed = track(material);
		material.shape = 'square';
		material.lighting = 'unlit';
		material.depth = 'flat';
		expect(changed()).toBe(false);
		material.shape = 'round';
		expect(changed()).toBe(true);
		material.lighting = 'sphere';
		expect(material.lights).toBe(true);
		material.depth = 'sphere';
		expect(material.defines).toEqual({
			USE_ROUND_POINTS: '',
			USE_SPHERE_LIGHTING: '',
			USE_SPHERE_DEPTH: '',
		});
		material.lighting = 'normals';
		expect(material.defines).toEqual({
			USE_ROUND_POINTS: '',
			USE_NORMAL_LIGHTING: '',
			USE_SPHERE_DEPTH: '',
		});
		material.lighting = 'unlit';
		expect(material.lights).toBe(false);
		expect(changed()).toBe(true);
	});

	it('vertex colours (three.js defines USE_COLOR from vertexColors) and their colour space', () => {
		const material = new PointPropertiesMaterial({ vertexColorSpace: 'srgb' });
		const changed = track(material);
		expect(material.defines).toEqual({});
		material.vertexColors = true;
		expect(changed()).toBe(true);
		expect(material.defines).toEqual({ USE_SRGB_VERTEX_COLORS: '' });
		material.vertexColors = true;
		expect(changed()).toBe(false);
		material.vertexColorSpace = 'linear';
		expect(changed()).toBe(true);
		expect(material.defines).toEqual({});
	});

	it('uniform values never recompile', () => {
		const material = new PointPropertiesMaterial({ lighting: 'sphere', map: new Texture() });
		const changed = track(material);
		Object.assign(material, {
			pointSizeScaleFactor: 3,
			shininess: 0,
			opacity: 0.5,
			color: 0x123456,
		});
		material.attenuation = [0, 1, 0];
		expect(changed()).toBe(false);
	});

	it('rejects unknown choices by name', () => {
		const material = new PointPropertiesMaterial();
		expect(() => (material.shape = 'circle')).toThrow(/shape must be one of 'square', 'round'/);
		expect(() => (material.lighting = 'phong')).toThrow(TypeError);
		expect(() => (material.colorMode = 'point_color')).toThrow(/colorMode/);
		expect(() => new PointPropertiesMaterial({ depth: 'round' })).toThrow(/depth/);
	});
});

describe('program sharing', () => {
	it('equal features give equal program keys, different ones differ', () => {
		const key = (parameters) => new PointPropertiesMaterial(parameters).customProgramCacheKey();
		expect(key({ shape: 'round', color: 0xff0000 })).toBe(
			key({ shape: 'round', pointSizeScaleFactor: 9 }),
		);
		expect(key({ shape: 'round' })).not.toBe(key({ shape: 'square' }));
		expect(key({ lighting: 'sphere' })).not.toBe(key({ lighting: 'normals' }));
	});
});

describe('copy and clone', () => {
	it('carry features and values, with their own uniforms', () => {
		const source = new PointPropertiesMaterial({
			shape: 'round',
			lighting: 'sphere',
			pointSizeScaleFactor: 7,
			map: new Texture(),
		});
		const clone = source.clone();
		expect(clone).toBeInstanceOf(PointPropertiesMaterial);
		expect([clone.shape, clone.lighting, clone.pointSizeScaleFactor]).toEqual([
			'round',
			'sphere',
			7,
		]);
		expect(clone.defines).toEqual(source.defines);
		expect(clone.lights).toBe(true);
		expect(clone.map).toBeInstanceOf(Texture);
		clone.pointSizeScaleFactor = 1;
		clone.shape = 'square';
		expect(source.pointSizeScaleFactor).toBe(7);
		expect(source.shape).toBe('round');
	});
});

describe('onBeforeRender', () => {
	it('feeds pixel ratio, device range and viewport height; queries the range once per context', () => {
		const material = new PointPropertiesMaterial({ depth: 'sphere', alphaTest: 0.25 });
		const renderer = fakeRenderer({ range: [1, 64], pixelRatio: 2, viewportHeight: 40 });
		material.onBeforeRender(renderer);
		material.onBeforeRender(renderer);
		expect(renderer.gl.getParameter).toHaveBeenCalledTimes(1);
		expect(material.uniforms.pixelRatio.value).toBe(2);
		expect(material.uniforms.devicePointSizeRange.value.toArray()).toEqual([1, 64]);
		expect(material.uniforms.viewportHeight.value).toBe(40);
		expect(material.uniforms.alphaTest.value).toBe(0.25);
	});

	it('reports sizes beyond the device range: flag, one event per onset, one warning', () => {
		const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
		const material = new PointPropertiesMaterial({
			pointSizeScaleFactor: 40,
			pointSizeMaxValue: 40,
		});
		const events = [];
		material.addEventListener('clampedToDeviceRange', (event) => events.push(event));
		const renderer = fakeRenderer({ range: [1, 64], pixelRatio: 2 });
		material.onBeforeRender(renderer);
		expect(material.clampedToDeviceRange).toBe(true);
		material.onBeforeRender(renderer);
		expect(events).toHaveLength(1);
		expect(events[0]).toMatchObject({ size: 80, range: [1, 64] });
		material.pointSizeMaxValue = 30;
		material.onBeforeRender(renderer);
		expect(material.clampedToDeviceRange).toBe(false);
		material.pointSizeMaxValue = 40;
		material.onBeforeRender(renderer);
		expect(events).toHaveLength(2);
		expect(warn).toHaveBeenCalledTimes(1);
		expect(warn.mock.calls[0][0]).toMatch(/80 device px .* maximum of 64 px/);
		warn.mockRestore();
	});

	it('bounds sizes by the size at distance 0, which attenuation can make small', () => {
		const material = new PointPropertiesMaterial({
			pointSizeScaleFactor: 100,
			pointSizeMaxValue: 1000,
			attenuation: [4, 1, 0],
		});
		expect(material.largestPointSize()).toBe(25);
		material.attenuation = [0, 1, 0];
		expect(material.largestPointSize()).toBe(1000);
		material.pointSizeMinValue = 2000; // min > max: max wins
		expect(material.largestPointSize()).toBe(1000);
	});
});
