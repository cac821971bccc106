// Attribute colours: a point's colour from a survey attribute instead of (or
// blended with) its RGB: classification through a palette with per-class
// visibility, intensity with a range and gamma, elevation or any scalar
// attribute through a gradient. The material installs this module's properties;
// everything here is compiled in only when used (defines), and the attribute
// names become the shader's attribute declarations, so any BufferAttribute of
// the geometry can be read (x3d-pack's non-normalized Uint16 intensity, Uint8
// classification, …: the shader sees their integer values as floats).
import {
	Color,
	DataTexture,
	NearestFilter,
	RGBAFormat,
	UnsignedByteType,
	Vector2,
	Vector3,
} from 'three';
import {
	CLASS_COUNT,
	GRADIENTS,
	MAX_GRADIENT_STOPS,
	defaultClassColor,
	hexToBytes,
} from './palettes.js';
import { checkChoice } from './features.js';

export const COLOR_BY = Object.freeze([
	'color',
	'classification',
	'intensity',
	'elevation',
	'attribute',
]);
const COLOR_BY_DEFINES = {
	classification: 'CLASSIFICATION_COLOR',
	intensity: 'INTENSITY_COLOR',
	elevation: 'ELEVATION_COLOR',
	attribute: 'SCALAR_COLOR',
};
export const GRADIENT_NAMES = Object.freeze(Object.keys(GRADIENTS));

// Attributes three.js declares itself, which a colour attribute must not redeclare.
const RESERVED_ATTRIBUTES = new Set([
	'position',
	'normal',
	'color',
	'uv',
	'uv1',
	'uv2',
	'uv3',
	'tangent',
	'skinIndex',
	'skinWeight',
	'instanceMatrix',
	'instanceColor',
	'morphTarget0',
]);

const _color = /*@__PURE__*/ new Color();

/** A three.js colour (any ColorRepresentation) as its sRGB components. */
function srgbComponents(color) {
	_color.set(color);
	_color.getRGB(_color, 'srgb');
	return _color.toArray();
}

/**
 * The 256 classes' colours (8-bit sRGB) and visibility, as one RGBA8 texture the
 * vertex shader reads with texelFetch (alpha 255 visible, 0 hidden). One palette
 * may be shared by many materials (a streaming cloud's many Points objects).
 */
export class ClassificationPalette {
	constructor() {
		this.isClassificationPalette = true;
		const data = new Uint8Array(CLASS_COUNT * 4);
		this.texture = new DataTexture(data, CLASS_COUNT, 1, RGBAFormat, UnsignedByteType);
		this.texture.magFilter = NearestFilter;
		this.texture.minFilter = NearestFilter;
		this.texture.generateMipmaps = false;
		this.texture.name = 'ClassificationPalette';
		/** Bumped on every change; materials recompile when the number of hidden classes turns 0 or not. */
		this.version = 0;
		this.reset();
	}

	/** The ASPRS colours (palettes.js) and every class visible. */
	reset() {
		for (let c = 0; c < CLASS_COUNT; c++) {
			this.texture.image.data.set([...defaultClassColor(c), 255], c * 4);
		}
		this._changed();
		return this;
	}

	/** Sets a class's colour: a hex number or CSS string (sRGB), or a linear THREE.Color. */
	setColor(classValue, color) {
		const i = this._index(classValue);
		const bytes =
			typeof color === 'number'
				? hexToBytes(color)
				: srgbComponents(color).map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255));
		this.texture.image.data.set(bytes, i * 4);
		this._changed();
		return this;
	}

	/** The class's colour as 8-bit sRGB [r, g, b]. */
	getColor(classValue) {
		const i = this._index(classValue) * 4;
		return Array.from(this.texture.image.data.subarray(i, i + 3));
	}

	setVisible(classValue, visible) {
		this.texture.image.data[this._index(classValue) * 4 + 3] = visible ? 255 : 0;
		this._changed();
		return this;
	}

	isVisible(classValue) {
		return this.texture.image.data[this._index(classValue) * 4 + 3] !== 0;
	}

	/** How many classes are hidden; with none, the visibility test is compiled out. */
	get hiddenCount() {
		let hidden = 0;
		for (let c = 0; c < CLASS_COUNT; c++) if (this.texture.image.data[c * 4 + 3] === 0) hidden++;
		return hidden;
	}

	dispose() {
		this.texture.dispose();
	}

	_index(classValue) {
		if (!Number.isInteger(classValue) || classValue < 0 || classValue >= CLASS_COUNT)
			throw new RangeError(
				`ClassificationPalette: class must be an integer 0–255, got ${classValue}`,
			);
		return classValue;
	}

	_changed() {
		this.texture.needsUpdate = true;
		this.version++;
	}
}

/**
 * Gradient stops, normalized: `name` of GRADIENTS, or [[t, colour], …] with t in
 * [0, 1] ascending (colours as hex / CSS strings, sRGB) → { name, stops: [[t, [r, g, b] sRGB 0–1]], even }.
 */
export function resolveGradient(gradient) {
	let stops;
	let name = null;
	if (typeof gradient === 'string') {
		name = checkChoice('gradient', gradient, GRADIENT_NAMES);
		stops = GRADIENTS[name];
	} else if (Array.isArray(gradient)) {
		stops = gradient;
	} else {
		throw new TypeError(
			`PointPropertiesMaterial: gradient must be one of ${GRADIENT_NAMES.join(', ')} or [[t, color], …], got ${JSON.stringify(gradient)}`,
		);
	}
	if (stops.length < 1 || stops.length > MAX_GRADIENT_STOPS)
		throw new RangeError(
			`PointPropertiesMaterial: a gradient has 1–${MAX_GRADIENT_STOPS} stops, got ${stops.length}`,
		);
	const resolved = stops.map(([t, color], i) => {
		if (!Number.isFinite(t) || (i > 0 && t < stops[i - 1][0]))
			throw new RangeError(
				`PointPropertiesMaterial: gradient stop positions must be finite and ascending (stop ${i}: ${t})`,
			);
		const rgb =
			typeof color === 'number' ? hexToBytes(color).map((c) => c / 255) : srgbComponents(color);
		return [t, rgb];
	});
	const n = resolved.length;
	const even =
		n > 1 &&
		resolved.every(
			([t], i) =>
				Math.abs(t - resolved[0][0] - (i / (n - 1)) * (resolved[n - 1][0] - resolved[0][0])) < 1e-9,
		);
	return { name, stops: resolved, even };
}

const INTENSITY_GRADIENT = resolveGradient('grayscale');

function checkAttributeName(option, name) {
	if (typeof name !== 'string' || !/^[A-Za-z_][A-Za-z0-9_]*$/.test(name) || name.startsWith('gl_'))
		throw new TypeError(
			`PointPropertiesMaterial: ${option} must name a BufferAttribute with a GLSL identifier, got ${JSON.stringify(name)}`,
		);
	if (RESERVED_ATTRIBUTES.has(name))
		throw new TypeError(
			`PointPropertiesMaterial: ${option} cannot be three.js's own attribute '${name}'`,
		);
	return name;
}

function setRange(target, value) {
	if (Array.isArray(value)) target.fromArray(value);
	else target.copy(value);
}

/** The attribute-colour module the material installs (see PointPropertiesMaterial.js). */
export const attributeColors = {
	uniforms() {
		return {
			classificationPalette: { value: null },
			gradientColors: { value: new Float32Array(3) },
			gradientPositions: { value: new Float32Array(1) },
			scalarRange: { value: new Vector2(0, 1) },
			scalarGamma: { value: 1 },
			elevationAxisView: { value: new Vector3(0, 1, 0) },
			elevationOffset: { value: 0 },
			attributeColorWeight: { value: 1 },
		};
	},

	init(material) {
		material._attributeColors = {
			colorBy: 'color',
			classificationAttribute: 'classification',
			intensityAttribute: 'intensity',
			colorAttribute: null,
			intensityRange: new Vector2(0, 65535),
			intensityGamma: 1,
			elevationRange: new Vector2(0, 1),
			elevationAxis: new Vector3(0, 1, 0),
			attributeRange: new Vector2(0, 1),
			gradient: resolveGradient('viridis'),
			gradientSource: 'viridis',
			palette: new ClassificationPalette(),
			paletteVersion: -1,
			hidden: 0,
			warned: new Set(),
		};
		material.uniforms.classificationPalette.value = material._attributeColors.palette.texture;
	},

	copy(material, source) {
		const from = source._attributeColors;
		const to = material._attributeColors;
		Object.assign(to, {
			...from,
			intensityRange: from.intensityRange.clone(),
			elevationRange: from.elevationRange.clone(),
			elevationAxis: from.elevationAxis.clone(),
			attributeRange: from.attributeRange.clone(),
			warned: new Set(),
		});
		material.uniforms.classificationPalette.value = to.palette.texture;
	},

	/** The defines of the attribute-colour state (merged with the material's own). */
	defines(material) {
		const state = material._attributeColors;
		const defines = {};
		const mode = state.colorBy;
		const filter = state.hidden > 0;
		if (mode !== 'color') {
			defines.USE_ATTRIBUTE_COLOR = '';
			defines[COLOR_BY_DEFINES[mode]] = '';
		}
		if (filter) defines.USE_CLASS_FILTER = '';
		const classification = mode === 'classification' || filter;
		if (classification) defines.CLASSIFICATION_ATTRIBUTE = state.classificationAttribute;
		const scalar =
			mode === 'intensity'
				? state.intensityAttribute
				: mode === 'attribute'
					? (state.colorAttribute ?? 'intensity')
					: null;
		if (scalar) {
			defines.SCALAR_ATTRIBUTE = scalar;
			if (classification && scalar === state.classificationAttribute)
				defines.SCALAR_IS_CLASSIFICATION = '';
		}
		if (mode !== 'color' && mode !== 'classification') {
			const gradient = mode === 'intensity' ? INTENSITY_GRADIENT : state.gradient;
			defines.GRADIENT_STOPS = String(gradient.stops.length);
			if (gradient.even) defines.GRADIENT_EVEN = '';
		}
		return defines;
	},

	/** Per-draw values: the palette's visibility, the gradient, the active range, the elevation frame. */
	onBeforeRender(material, renderer, scene, camera, geometry, object) {
		const state = material._attributeColors;
		const u = material.uniforms;
		if (state.paletteVersion !== state.palette.version) {
			state.paletteVersion = state.palette.version;
			const hidden = state.palette.hiddenCount;
			if (hidden > 0 !== state.hidden > 0) {
				state.hidden = hidden;
				material._updateFeatures();
			}
			state.hidden = hidden;
		}
		const mode = state.colorBy;
		if (mode === 'color' && state.hidden === 0) return;
		this._checkAttributes(material, geometry, object);
		if (mode === 'color' || mode === 'classification') return;

		const gradient = mode === 'intensity' ? INTENSITY_GRADIENT : state.gradient;
		writeGradient(u, gradient);
		const range =
			mode === 'intensity'
				? state.intensityRange
				: mode === 'elevation'
					? state.elevationRange
					: state.attributeRange;
		let min = range.x;
		if (mode === 'elevation') {
			// elevation = axis · (C v) = (Rᵀ axis) · v + axis · t for the eye-space position v
			// and the camera's world matrix C = [R t]: the large translation stays on the CPU, in
			// float64, and the shader adds only (axis · t − min), the camera's height above min.
			const e = camera.matrixWorld.elements;
			const a = state.elevationAxis;
			u.elevationAxisView.value.set(
				e[0] * a.x + e[1] * a.y + e[2] * a.z,
				e[4] * a.x + e[5] * a.y + e[6] * a.z,
				e[8] * a.x + e[9] * a.y + e[10] * a.z,
			);
			u.elevationOffset.value = e[12] * a.x + e[13] * a.y + e[14] * a.z - min;
			min = 0;
		}
		const span = range.y - range.x;
		u.scalarRange.value.set(min, span !== 0 ? 1 / span : 1e30);
		u.scalarGamma.value = mode === 'intensity' ? Math.max(state.intensityGamma, 1e-3) : 1;
	},

	_checkAttributes(material, geometry, object) {
		const state = material._attributeColors;
		const needed = [];
		if (state.colorBy === 'classification' || state.hidden > 0)
			needed.push(state.classificationAttribute);
		if (state.colorBy === 'intensity') needed.push(state.intensityAttribute);
		if (state.colorBy === 'attribute') needed.push(state.colorAttribute ?? 'intensity');
		for (const name of needed) {
			if (geometry?.attributes[name] || state.warned.has(name)) continue;
			state.warned.add(name);
			console.warn(
				`PointPropertiesMaterial: colorBy '${state.colorBy}' reads the attribute '${name}', which ${object?.name ? `'${object.name}'` : 'a Points object'} has not: its points read 0.`,
			);
		}
	},

	install(prototype) {
		const feature = (name, check = (value) => value) => ({
			get() {
				return this._attributeColors[name];
			},
			set(value) {
				const checked = check(value);
				if (this._attributeColors[name] === checked) return;
				this._attributeColors[name] = checked;
				this._updateFeatures();
			},
			configurable: true,
		});
		const vector = (name) => ({
			get() {
				return this._attributeColors[name];
			},
			set(value) {
				setRange(this._attributeColors[name], value);
			},
			configurable: true,
		});
		Object.defineProperties(prototype, {
			colorBy: feature('colorBy', (value) => checkChoice('colorBy', value, COLOR_BY)),
			classificationAttribute: feature('classificationAttribute', (name) =>
				checkAttributeName('classificationAttribute', name),
			),
			intensityAttribute: feature('intensityAttribute', (name) =>
				checkAttributeName('intensityAttribute', name),
			),
			colorAttribute: feature('colorAttribute', (name) =>
				name === null ? null : checkAttributeName('colorAttribute', name),
			),
			intensityRange: vector('intensityRange'),
			elevationRange: vector('elevationRange'),
			elevationAxis: vector('elevationAxis'),
			attributeRange: vector('attributeRange'),
			intensityGamma: {
				get() {
					return this._attributeColors.intensityGamma;
				},
				set(value) {
					this._attributeColors.intensityGamma = value;
				},
				configurable: true,
			},
			attributeColorWeight: {
				get() {
					return this.uniforms.attributeColorWeight.value;
				},
				set(value) {
					this.uniforms.attributeColorWeight.value = value;
				},
				configurable: true,
			},
			gradient: {
				get() {
					return this._attributeColors.gradientSource;
				},
				set(value) {
					const state = this._attributeColors;
					state.gradient = resolveGradient(value);
					state.gradientSource = value;
					this._updateFeatures();
				},
				configurable: true,
			},
			classificationPalette: {
				get() {
					return this._attributeColors.palette;
				},
				set(palette) {
					if (!palette?.isClassificationPalette)
						throw new TypeError(
							'PointPropertiesMaterial: classificationPalette must be a ClassificationPalette',
						);
					const state = this._attributeColors;
					state.palette = palette;
					state.paletteVersion = -1;
					this.uniforms.classificationPalette.value = palette.texture;
				},
				configurable: true,
			},
		});
	},
};

function writeGradient(uniforms, gradient) {
	const n = gradient.stops.length;
	if (uniforms.gradientPositions.value.length !== n) {
		uniforms.gradientPositions.value = new Float32Array(n);
		uniforms.gradientColors.value = new Float32Array(n * 3);
	}
	gradient.stops.forEach(([t, rgb], i) => {
		uniforms.gradientPositions.value[i] = t;
		uniforms.gradientColors.value.set(rgb, i * 3);
	});
}
