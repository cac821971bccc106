// Which shader features a material needs, as #defines. Pure and three-free so the
// switching rules can be tested on their own. Defines come out in a fixed order:
// three.js builds its program cache key from them, so equal features share a program.

export const LIGHTING_MODES = Object.freeze(['unlit', 'sphere', 'normals']);
export const SHAPES = Object.freeze(['square', 'round']);
export const DEPTH_MODES = Object.freeze(['flat', 'sphere']);
export const VERTEX_COLOR_SPACES = Object.freeze(['linear', 'srgb']);
/** Working spaces: where colours are mixed and lit (three.js's linear, or X3D browsers' sRGB). */
export const COLOR_SPACES = Object.freeze(['linear', 'srgb']);

/** POINT_COLOR_MODE values; 3 is TEXTURE_AND_POINT_COLOR with the draft's additive rule. */
const COLOR_MODE_DEFINES = Object.freeze({
	POINT_COLOR: 0,
	TEXTURE_COLOR: 1,
	TEXTURE_AND_POINT_COLOR: 2,
});
const ADDITIVE_TEXTURE_AND_POINT_COLOR = 3;
export const COLOR_MODES = Object.freeze(Object.keys(COLOR_MODE_DEFINES));

/**
 * @param {{ hasMap: boolean, colorMode: string, additiveColorMode: boolean, shape: string,
 *   lighting: string, depth: string, vertexColors: boolean, vertexColorSpace: string,
 *   colorSpace: string, outputSRGB: boolean }} features
 *   outputSRGB: the renderer draws to the sRGB canvas (not a linear render target).
 * @returns {Record<string, string>}
 */
export function featureDefines(features) {
	/** @type {Record<string, string>} */
	const defines = {};
	if (features.hasMap) {
		defines.USE_POINT_MAP = '';
		const mode = COLOR_MODE_DEFINES[features.colorMode];
		const additive =
			mode === COLOR_MODE_DEFINES.TEXTURE_AND_POINT_COLOR && features.additiveColorMode;
		defines.POINT_COLOR_MODE = String(additive ? ADDITIVE_TEXTURE_AND_POINT_COLOR : mode);
	}
	if (features.shape === 'round') defines.USE_ROUND_POINTS = '';
	if (features.lighting === 'sphere') defines.USE_SPHERE_LIGHTING = '';
	if (features.lighting === 'normals') defines.USE_NORMAL_LIGHTING = '';
	if (features.depth === 'sphere') defines.USE_SPHERE_DEPTH = '';
	const space = features.colorSpace ?? 'linear';
	if (features.vertexColors && features.vertexColorSpace !== space) {
		// Converted per vertex, so colours are interpolated in the working space.
		if (space === 'linear') defines.USE_SRGB_VERTEX_COLORS = '';
		else defines.USE_LINEAR_VERTEX_COLORS = '';
	}
	if (space === 'srgb') {
		defines.USE_SRGB_WORKING_SPACE = '';
		// The result is already what an sRGB canvas shows; a linear target gets it decoded.
		if (features.outputSRGB !== false) defines.OUTPUT_IS_WORKING_SPACE = '';
	}
	return defines;
}

/** A short stable string naming the features, e.g. for customProgramCacheKey. */
export function definesKey(defines) {
	return Object.entries(defines)
		.map(([name, value]) => (value === '' ? name : `${name}=${value}`))
		.join(',');
}

/** Returns `value` if it is one of `allowed`, else throws a TypeError naming the option. */
export function checkChoice(name, value, allowed) {
	if (allowed.includes(value)) return value;
	throw new TypeError(
		`PointPropertiesMaterial: ${name} must be one of ${allowed.map((a) => `'${a}'`).join(', ')}, got ${JSON.stringify(value)}`,
	);
}
