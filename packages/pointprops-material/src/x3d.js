// X3D field values (as a loader has them) to PointPropertiesMaterial parameters.
// Accepts what direct callers may hand over: lower-case HTML attribute names, values
// still as attribute strings, and the draft's name pointSizeAttenuation as another
// name for attenuation (the X3D loader's core resolves the draft's rule before this).
import { Color, LinearSRGBColorSpace, SRGBColorSpace } from 'three';
import { COLOR_MODES } from './features.js';

/** PointProperties' fields and X3D defaults (X3D 4.0, 12.4.7; the draft's colorMode). */
export const X3D_POINT_PROPERTIES = Object.freeze({
	pointSizeScaleFactor: 1,
	pointSizeMinValue: 1,
	pointSizeMaxValue: 1,
	attenuation: Object.freeze([1, 0, 0]),
	colorMode: 'TEXTURE_AND_POINT_COLOR',
});

/** Material's defaults (X3D 4.0, 12.4.4); colours are sRGB. */
export const X3D_MATERIAL = Object.freeze({
	diffuseColor: Object.freeze([0.8, 0.8, 0.8]),
	emissiveColor: Object.freeze([0, 0, 0]),
	specularColor: Object.freeze([0, 0, 0]),
	shininess: 0.2,
	ambientIntensity: 0.2,
	transparency: 0,
});

/** UnlitMaterial's defaults (X3D 4.0, 12.4.8). */
export const X3D_UNLIT_MATERIAL = Object.freeze({
	emissiveColor: Object.freeze([1, 1, 1]),
	transparency: 0,
});

/** X3DOM and the thesis alpha-test textured points at 0.5 instead of sorting them. */
const SPRITE_ALPHA_TEST = 0.5;

/**
 * Builds constructor parameters for PointPropertiesMaterial.fromX3D (see README.md).
 * `options.warn(message, field, node)` receives every problem with the values (`node`:
 * 'pointProperties' or 'material'); without it they go to console.warn.
 */
export function x3dMaterialParameters(pointProperties, material, texture, options = {}) {
	const warnOf = options.warn ?? consoleWarn;
	const points = fieldsOf(pointProperties);
	// A pass, not a rule: read as attenuation is (3 numbers), and only when attenuation is absent.
	if (!points.has('attenuation') && points.has('pointsizeattenuation'))
		points.set('attenuation', points.get('pointsizeattenuation'));
	const report = (message, field) => warnOf(message, field, 'pointProperties');
	const appearance = materialParameters(
		material,
		options,
		colorIn(options.colorSpace ?? 'linear'),
		(message, field) => warnOf(message, field, 'material'),
	);
	const transparent = appearance.opacity < 1 || !!options.vertexAlpha;
	return {
		pointSizeScaleFactor: readNumber(points, 'pointSizeScaleFactor', X3D_POINT_PROPERTIES, report),
		pointSizeMinValue: readNumber(points, 'pointSizeMinValue', X3D_POINT_PROPERTIES, report),
		pointSizeMaxValue: readNumber(points, 'pointSizeMaxValue', X3D_POINT_PROPERTIES, report),
		attenuation: [...readVector(points, 'attenuation', X3D_POINT_PROPERTIES, report)],
		colorMode: options.colorMode ?? readColorMode(points, report),
		additiveColorMode: !!options.additiveColorMode,
		map: texture ?? null,
		vertexColors: !!options.vertexColors,
		vertexColorSpace: options.vertexColorSpace ?? 'linear',
		colorSpace: options.colorSpace ?? 'linear',
		shape: options.shape ?? 'square',
		depth: options.depth ?? 'flat',
		densitySize: !!options.densitySize,
		...appearance,
		transparent,
		alphaTest: texture && !transparent ? SPRITE_ALPHA_TEST : 0,
	};
}

/** X3D's sRGB numbers as a Color in the working space: linearised, or as they are for 'srgb'. */
const colorIn = (space) => (rgb) =>
	space === 'srgb' ? new Color().setRGB(rgb[0], rgb[1], rgb[2], LinearSRGBColorSpace) : srgb(rgb);

function materialParameters(material, options, color, report) {
	const { lighting, problem } = x3dPointLighting({
		lighting: options.lighting,
		normals: !!options.normals,
		materialType: material ? String(material.type ?? 'Material') : null,
	});
	if (problem) report(problem, 'lighting');
	if (!material) {
		// No Material: X3D turns lighting off and draws white (or the Color node's colours).
		return { lighting, emissive: color([1, 1, 1]), opacity: 1 };
	}
	const fields = fieldsOf(material);
	if (String(material.type ?? 'Material').toLowerCase() === 'unlitmaterial') {
		return {
			lighting,
			emissive: color(readVector(fields, 'emissiveColor', X3D_UNLIT_MATERIAL, report)),
			opacity: 1 - readNumber(fields, 'transparency', X3D_UNLIT_MATERIAL, report),
		};
	}
	return {
		lighting,
		color: color(readVector(fields, 'diffuseColor', X3D_MATERIAL, report)),
		emissive: color(readVector(fields, 'emissiveColor', X3D_MATERIAL, report)),
		specular: color(readVector(fields, 'specularColor', X3D_MATERIAL, report)),
		shininess: readNumber(fields, 'shininess', X3D_MATERIAL, report),
		ambientIntensity: readNumber(fields, 'ambientIntensity', X3D_MATERIAL, report),
		opacity: 1 - readNumber(fields, 'transparency', X3D_MATERIAL, report),
	};
}

/**
 * How X3D points are lit: the project's one statement of the rule, applied where the
 * material is chosen (the loader calls it before fromX3D; fromX3D applies it to what it
 * is given, which changes nothing already decided). No Material or an UnlitMaterial:
 * unlit (X3D). Otherwise the asked lighting — 'normals' only where there are normals —
 * or, by default, lit by the normals where there are some (X3D 4), else unlit;
 * 'sphere' is this project's opt-in.
 * @param {{ lighting?: 'unlit' | 'sphere' | 'normals', normals: boolean, materialType: string | null }} facts
 * @returns {{ lighting: 'unlit' | 'sphere' | 'normals', problem?: string }}
 */
export function x3dPointLighting({ lighting, normals, materialType }) {
	if (materialType === null || materialType.toLowerCase() === 'unlitmaterial')
		return { lighting: 'unlit' };
	if (lighting === 'normals' && !normals)
		return {
			lighting: 'unlit',
			problem: "lighting 'normals' needs a normal per point; drawing the points unlit",
		};
	return { lighting: lighting ?? (normals ? 'normals' : 'unlit') };
}

function srgb([r, g, b]) {
	return new Color().setRGB(r, g, b, SRGBColorSpace);
}

/** The object's fields by lower-case name, so `pointsizescalefactor` finds `pointSizeScaleFactor`. */
function fieldsOf(object) {
	const fields = new Map();
	for (const [name, value] of Object.entries(object ?? {})) {
		if (value !== undefined && value !== null) fields.set(name.toLowerCase(), value);
	}
	return fields;
}

/** Numbers from a number, an array, or an attribute string ("1 0 0.01", "1,0,0"). */
function toNumbers(value) {
	if (typeof value === 'number') return [value];
	if (typeof value === 'string')
		return value
			.split(/[\s,]+/)
			.filter(Boolean)
			.map(Number);
	if (Array.isArray(value) || ArrayBuffer.isView(value))
		return Array.from(/** @type {ArrayLike<unknown>} */ (value), Number);
	return [NaN];
}

function readNumber(fields, name, defaults, report) {
	const raw = fields.get(name.toLowerCase());
	if (raw === undefined) return defaults[name];
	const [value] = toNumbers(raw);
	if (Number.isFinite(value)) return value;
	report(`${name} ${JSON.stringify(raw)} is not a number; using ${defaults[name]}`, name);
	return defaults[name];
}

function readVector(fields, name, defaults, report) {
	const raw = fields.get(name.toLowerCase());
	if (raw === undefined) return defaults[name];
	const values = toNumbers(raw);
	if (values.length === 3 && values.every(Number.isFinite)) return values;
	report(
		`${name} ${JSON.stringify(raw)} is not 3 numbers; using ${defaults[name].join(' ')}`,
		name,
	);
	return defaults[name];
}

function readColorMode(fields, report) {
	if (!fields.has('colormode')) return X3D_POINT_PROPERTIES.colorMode;
	const raw = fields.get('colormode');
	// SFString may still carry its quotes ('"POINT_COLOR"'); X3D enumerations are upper case.
	const mode = String(raw).trim().replace(/^"|"$/g, '').toUpperCase();
	if (COLOR_MODES.includes(mode)) return mode;
	report(
		`colorMode ${JSON.stringify(raw)} is not one of ${COLOR_MODES.join(', ')}; using ${X3D_POINT_PROPERTIES.colorMode}`,
		'colorMode',
	);
	return X3D_POINT_PROPERTIES.colorMode;
}

function consoleWarn(message) {
	console.warn(`PointPropertiesMaterial.fromX3D: ${message}`);
}
