import {
	Color,
	SRGBColorSpace,
	ShaderMaterial,
	UniformsLib,
	UniformsUtils,
	Vector2,
	Vector3,
	Vector4,
} from 'three';
import vertexShader from './shaders/pointprops.vert.glsl.js';
import fragmentShader from './shaders/pointprops.frag.glsl.js';
import { MIN_DENOMINATOR } from './shaders/pointprops_common.glsl.js';
import {
	COLOR_MODES,
	COLOR_SPACES,
	DEPTH_MODES,
	LIGHTING_MODES,
	SHAPES,
	VERTEX_COLOR_SPACES,
	checkChoice,
	definesKey,
	featureDefines,
} from './features.js';
import { devicePointSizeRange } from './device-range.js';
import { x3dMaterialParameters } from './x3d.js';
import { attributeColors } from './attribute-colors.js';
import { densitySize } from './density-size.js';

/**
 * Feature modules that add properties, uniforms and defines of their own (kept
 * apart so that each lives in one module): { uniforms(), init(material),
 * defines(material), onBeforeRender(material, ...), copy(material, source), dispose?(material),
 * install(prototype) }.
 */
const MODULES = [attributeColors, densitySize];

/** Number-valued properties, each proxying the uniform of its name. */
const NUMBER_UNIFORMS = [
	'pointSizeScaleFactor',
	'pointSizeMinValue',
	'pointSizeMaxValue',
	'shininess',
	'ambientIntensity',
	'opacity',
];

/** Colour properties (three.js names) and their uniforms, in the linear working space. */
const COLOR_UNIFORMS = { color: 'diffuse', emissive: 'emissive', specular: 'specular' };

const _viewport = /*@__PURE__*/ new Vector4();

function ownUniforms() {
	return {
		pointSizeScaleFactor: { value: 1 },
		pointSizeMinValue: { value: 1 },
		pointSizeMaxValue: { value: 1 },
		attenuation: { value: new Vector3(1, 0, 0) },
		pixelRatio: { value: 1 },
		devicePointSizeRange: { value: new Vector2(1, 1024) },
		viewportHeight: { value: 1 },
		diffuse: { value: new Color(0xcccccc) },
		emissive: { value: new Color(0x000000) },
		specular: { value: new Color(0x000000) },
		shininess: { value: 0.2 },
		ambientIntensity: { value: 0.2 },
		opacity: { value: 1 },
		map: { value: null },
		alphaTest: { value: 0 },
	};
}

/**
 * A ShaderMaterial for THREE.Points implementing X3D 4.0 PointProperties: attenuated
 * sizes, point sprites with the draft's colour modes, unlit / sphere-lit / normal-lit
 * Blinn-Phong with X3D's lighting equation, round splats and sphere depth. Every
 * feature is a #define, compiled in only when used. See README.md for the behaviour
 * in every edge case.
 */
export class PointPropertiesMaterial extends ShaderMaterial {
	/** @param {object} [parameters] see README.md; also any three.js Material property */
	constructor(parameters = {}) {
		super({ vertexShader, fragmentShader, fog: true, clipping: true });
		this.isPointPropertiesMaterial = true;
		this.type = 'PointPropertiesMaterial';
		this.uniforms = UniformsUtils.merge([
			UniformsLib.lights,
			UniformsLib.fog,
			ownUniforms(),
			...MODULES.map((module) => module.uniforms()),
		]);
		this.clampedToDeviceRange = false;
		this._warnedDeviceClamp = false;
		this._features = {
			hasMap: false,
			colorMode: 'TEXTURE_AND_POINT_COLOR',
			additiveColorMode: false,
			shape: 'square',
			lighting: 'unlit',
			depth: 'flat',
			vertexColors: this.vertexColors,
			vertexColorSpace: 'linear',
			colorSpace: 'linear',
			outputSRGB: true,
		};
		for (const module of MODULES) module.init(this);
		// X3D's defaults: unlit points show UnlitMaterial's white emissive colour, lit
		// ones Material's black (diffuse 0.8, specular 0, shininess 0.2, ambient 0.2).
		const lighting = parameters.lighting ?? 'unlit';
		const emissive = parameters.emissive ?? (lighting === 'unlit' ? 0xffffff : 0x000000);
		this.setValues({ ...parameters, lighting, emissive });
		this._updateFeatures();
	}

	/**
	 * The material a loader uses for a PointSet or POINTS BinaryGeometry; see README.md
	 * ("fromX3D") for the contract.
	 */
	static fromX3D(pointProperties, material, texture, options = {}) {
		return new PointPropertiesMaterial(
			x3dMaterialParameters(pointProperties, material, texture, options),
		);
	}

	/** Eye-space Euclidean attenuation (1 0 0 by default); arrays are accepted. */
	get attenuation() {
		return this.uniforms.attenuation.value;
	}
	set attenuation(value) {
		if (Array.isArray(value)) this.uniforms.attenuation.value.fromArray(value);
		else this.uniforms.attenuation.value.copy(value);
	}

	/** The sprite texture shown on every point, or null. */
	get map() {
		return this.uniforms.map.value;
	}
	set map(texture) {
		this.uniforms.map.value = texture ?? null;
		this._setFeature('hasMap', !!texture);
	}

	/** How the texture combines with the point colour (only matters with a map). */
	get colorMode() {
		return this._features.colorMode;
	}
	set colorMode(value) {
		this._setFeature('colorMode', checkChoice('colorMode', value, COLOR_MODES));
	}

	/** TEXTURE_AND_POINT_COLOR adds RGB (the draft's rule) instead of multiplying. */
	get additiveColorMode() {
		return this._features.additiveColorMode;
	}
	set additiveColorMode(value) {
		this._setFeature('additiveColorMode', !!value);
	}

	/** 'square' (GL points) or 'round' (fragments outside the disc are discarded). */
	get shape() {
		return this._features.shape;
	}
	set shape(value) {
		this._setFeature('shape', checkChoice('shape', value, SHAPES));
	}

	/** 'unlit' (X3D 4 points without normals), 'sphere' (the thesis's hemispheres) or 'normals'. */
	get lighting() {
		return this._features.lighting;
	}
	set lighting(value) {
		this._setFeature('lighting', checkChoice('lighting', value, LIGHTING_MODES));
	}

	/** 'flat' (GL's point depth) or 'sphere' (per-fragment depth of a sphere; costs early-Z). */
	get depth() {
		return this._features.depth;
	}
	set depth(value) {
		this._setFeature('depth', checkChoice('depth', value, DEPTH_MODES));
	}

	/** 'linear' (three.js's convention) or 'srgb' (decoded in the vertex shader, e.g. raw Uint8 X3D colours). */
	get vertexColorSpace() {
		return this._features.vertexColorSpace;
	}
	set vertexColorSpace(value) {
		this._setFeature(
			'vertexColorSpace',
			checkChoice('vertexColorSpace', value, VERTEX_COLOR_SPACES),
		);
	}

	/**
	 * The working space: 'linear' (three.js's: colour properties are linear, mixed and
	 * lit in linear RGB) or 'srgb' (X3D browsers': colour properties hold sRGB values,
	 * texels and vertex colours are mixed as sRGB, and the result is shown as it is).
	 */
	get colorSpace() {
		return this._features.colorSpace;
	}
	set colorSpace(value) {
		this._setFeature('colorSpace', checkChoice('colorSpace', value, COLOR_SPACES));
	}

	dispose() {
		for (const module of MODULES) module.dispose?.(this);
		super.dispose();
	}

	// Material's own property, made an accessor so a change recompiles. Material's
	// constructor assigns it before this class has set anything up.
	get vertexColors() {
		return this._vertexColors ?? false;
	}
	set vertexColors(value) {
		this._vertexColors = !!value;
		if (this._features) this._setFeature('vertexColors', this._vertexColors);
	}

	customProgramCacheKey() {
		return `${definesKey(this.defines)}|${super.customProgramCacheKey()}`;
	}

	/** Feeds the per-renderer values: pixel ratio, device point-size range, viewport height. */
	onBeforeRender(renderer, scene, camera, geometry, object) {
		for (const module of MODULES)
			module.onBeforeRender(this, renderer, scene, camera, geometry, object);
		const range = devicePointSizeRange(renderer);
		const pixelRatio = renderer.getPixelRatio();
		this.uniforms.devicePointSizeRange.value.set(range[0], range[1]);
		this.uniforms.pixelRatio.value = pixelRatio;
		this.uniforms.alphaTest.value = this.alphaTest;
		// Whether the sRGB working space's result goes to the canvas as it is (a define;
		// switching between an sRGB canvas and a linear target swaps cached programs).
		if (this._features.colorSpace === 'srgb')
			this._setFeature(
				'outputSRGB',
				renderer.getRenderTarget() === null && renderer.outputColorSpace === SRGBColorSpace,
			);
		// Sphere depth and density sizes need it; it costs nothing to keep current for the rest.
		this.uniforms.viewportHeight.value = renderer.getCurrentViewport(_viewport).w;
		this._checkDeviceClamp(this.largestPointSize() * pixelRatio, range);
	}

	/**
	 * The largest size any point can get, in CSS pixels: the size at distance 0, since
	 * with attenuation components >= 0 the size never grows with distance.
	 */
	largestPointSize() {
		const { attenuation, pointSizeScaleFactor, pointSizeMinValue, pointSizeMaxValue } =
			this.uniforms;
		const a = Math.max(attenuation.value.x, 0);
		const size = pointSizeScaleFactor.value / Math.max(a, MIN_DENOMINATOR);
		return Math.min(Math.max(size, pointSizeMinValue.value), pointSizeMaxValue.value);
	}

	copy(source) {
		super.copy(source);
		this._features = { ...source._features };
		for (const module of MODULES) module.copy(this, source);
		this.clampedToDeviceRange = false;
		this._warnedDeviceClamp = false;
		this._updateFeatures();
		return this;
	}

	_checkDeviceClamp(largestDeviceSize, range) {
		const clamped = largestDeviceSize > range[1];
		if (clamped && !this.clampedToDeviceRange) {
			if (!this._warnedDeviceClamp) {
				console.warn(
					`PointPropertiesMaterial: points up to ${largestDeviceSize} device px are drawn at the GPU's maximum of ${range[1]} px (ALIASED_POINT_SIZE_RANGE).`,
				);
				this._warnedDeviceClamp = true;
			}
			// An event of its own (three's event map types only 'dispose').
			this.dispatchEvent(
				/** @type {any} */ ({ type: 'clampedToDeviceRange', size: largestDeviceSize, range }),
			);
		}
		this.clampedToDeviceRange = clamped;
	}

	_setFeature(name, value) {
		if (!this._features || this._features[name] === value) return;
		this._features[name] = value;
		if (name === 'vertexColors') this.needsUpdate = true; // three's USE_COLOR follows it
		this._updateFeatures();
	}

	// Recomputes the defines; recompiles (needsUpdate) only when they really change.
	_updateFeatures() {
		const defines = featureDefines(this._features);
		for (const module of MODULES) Object.assign(defines, module.defines(this));
		const lights = this._features.lighting !== 'unlit';
		if (definesKey(defines) === definesKey(this.defines) && lights === this.lights) return;
		this.defines = defines;
		this.lights = lights;
		this.needsUpdate = true;
	}
}

for (const module of MODULES) module.install(PointPropertiesMaterial.prototype);

for (const uniform of NUMBER_UNIFORMS) {
	Object.defineProperty(PointPropertiesMaterial.prototype, uniform, {
		get() {
			return this.uniforms[uniform].value;
		},
		set(value) {
			// Material's constructor assigns opacity before the uniforms exist.
			if (this.uniforms?.[uniform]) this.uniforms[uniform].value = value;
		},
		configurable: true,
	});
}

for (const [property, uniform] of Object.entries(COLOR_UNIFORMS)) {
	Object.defineProperty(PointPropertiesMaterial.prototype, property, {
		get() {
			return this.uniforms[uniform].value;
		},
		/** Accepts anything THREE.Color.set does; hex numbers and CSS strings are sRGB. */
		set(value) {
			this.uniforms[uniform].value.set(value);
		},
		configurable: true,
	});
}
