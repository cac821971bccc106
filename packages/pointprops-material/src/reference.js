// A float64 JavaScript model of what PointPropertiesMaterial's shaders compute:
// the point size and the colour (and sphere depth) of every fragment. It is the
// oracle the browser tests compare rendered pixels with, and a readable statement
// of every edge-case rule. Plain JS, no three.js.
//
// Conventions (the same as the shaders):
// - eye (view) space is three.js's: the camera looks down -z, y is up;
// - colours are linear-light RGB(A) in [0, 1] (three.js's working space);
// - pointCoord is gl_PointCoord: [0, 1]², origin at the splat's top-left, y down;
// - directions are unit vectors in eye space; a light direction points towards the light.

export const COLOR_MODES = Object.freeze([
	'POINT_COLOR',
	'TEXTURE_COLOR',
	'TEXTURE_AND_POINT_COLOR',
]);

/** The attenuation denominator never goes below this, so 0 0 0 gives the formula's limit, not NaN. */
export const MIN_DENOMINATOR = 1e-30;

/** Distances are capped here so c·r² stays finite in float32 and 0·∞ can never make NaN. */
export const MAX_DISTANCE = 1e18;

/** The distance the size formula uses: the eye-space Euclidean length, as X3DOM and X_ITE do. */
export function viewDistance(eyePosition) {
	return Math.min(Math.hypot(eyePosition[0], eyePosition[1], eyePosition[2]), MAX_DISTANCE);
}

/**
 * X3D 4 PointProperties: clamp(scale / (a + b·r + c·r²), min, max) in CSS pixels,
 * written min(max(size, min), max) (the thesis's form), so min > max yields max.
 * Negative attenuation components count as 0 (X3D's range is [0, ∞)).
 */
export function attenuatedSize(params, distance) {
	const [a, b, c] = params.attenuation.map((k) => Math.max(k, 0));
	const denominator = Math.max(a + b * distance + c * distance * distance, MIN_DENOMINATOR);
	const size = params.pointSizeScaleFactor / denominator;
	return Math.min(Math.max(size, params.pointSizeMinValue), params.pointSizeMaxValue);
}

/**
 * gl_PointSize in device pixels: the attenuated size times the pixel ratio, clamped
 * to the GPU's ALIASED_POINT_SIZE_RANGE (so 0 draws at the device minimum, 1 px).
 */
export function pointSize(params, eyePosition, pixelRatio = 1, deviceRange = [1, Infinity]) {
	const size = attenuatedSize(params, viewDistance(eyePosition)) * pixelRatio;
	return Math.min(Math.max(size, deviceRange[0]), deviceRange[1]);
}

/** The point is drawn iff its clip position is finite and inside the clip volume. */
export function isPointDrawn(clipPosition) {
	const [x, y, z, w] = clipPosition;
	if (!clipPosition.every(Number.isFinite)) return false;
	return Math.abs(x) <= w && Math.abs(y) <= w && Math.abs(z) <= w;
}

// sRGB transfer functions with three.js's constants (ColorManagement.js, colorspace_pars_fragment):
// the project's one JavaScript copy (the loader's srgbToLinear is this one); the one GLSL
// copy is shaders/srgb.glsl.js.

export function srgbToLinear(c) {
	return c < 0.04045 ? c * 0.0773993808 : Math.pow(c * 0.9478672986 + 0.0521327014, 2.4);
}

export function linearToSrgb(c) {
	return c <= 0.0031308 ? c * 12.92 : 1.055 * Math.pow(c, 0.41666) - 0.055;
}

/** What lands in an 8-bit sRGB canvas for a linear colour: three's output encoding, then rounding. */
export function encodeSRGB8(rgb) {
	return rgb.slice(0, 3).map((c) => Math.round(clamp01(linearToSrgb(clamp01(c))) * 255));
}

/**
 * Normal blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) as the canvas does it: on the
 * encoded values, since the default framebuffer stores sRGB-encoded bytes.
 */
export function blendOverSRGB8(rgba, background8) {
	const source = encodeSRGB8(rgba);
	const alpha = clamp01(rgba[3]);
	return source.map((s, i) => Math.round(s * alpha + background8[i] * (1 - alpha)));
}

/**
 * The pixels a splat covers (GLES 3.0 §3.4: those whose centre lies inside the
 * size × size square around the point), each with its gl_PointCoord. `center` is
 * in window pixels with y down (image rows), pixel (x, y) having its centre at
 * (x + 0.5, y + 0.5). Centres exactly on the square's edge are left out.
 * @returns {Array<{ x: number, y: number, pointCoord: [number, number] }>}
 */
export function splatPixels(center, size) {
	/** @type {Array<{ x: number, y: number, pointCoord: [number, number] }>} */
	const pixels = [];
	const half = size / 2;
	for (let y = Math.floor(center[1] - half); y <= Math.ceil(center[1] + half); y++) {
		for (let x = Math.floor(center[0] - half); x <= Math.ceil(center[0] + half); x++) {
			const dx = x + 0.5 - center[0];
			const dy = y + 0.5 - center[1];
			if (Math.abs(dx) < half && Math.abs(dy) < half) {
				pixels.push({ x, y, pointCoord: [(dx + half) / size, (dy + half) / size] });
			}
		}
	}
	return pixels;
}

/**
 * The squared disc radius beyond which a round splat of `size` device pixels
 * discards (gl_PointCoord mapped to [-1, 1]²): the disc, 1, widened for splats
 * under √2 px so that the fragment nearest the centre (at most half a pixel
 * away on each axis) always stays. Otherwise a 1 px round point would vanish
 * whenever its centre is not near a pixel centre (1 − π/4, 21 % of points).
 */
export function roundLimit2(size) {
	return Math.max(1, 2 / (size * size));
}

/** gl_PointCoord mapped to [-1, 1]² with y up (eye-space orientation). */
export function discCoord(pointCoord) {
	return [pointCoord[0] * 2 - 1, 1 - pointCoord[1] * 2];
}

/**
 * The thesis's hemisphere normal, N = (x, y, √(1 − x² − y²)), with the root's argument
 * clamped at 0: outside the disc (a square splat's corners) N lies in the screen plane.
 */
export function sphereNormal(pointCoord) {
	const [x, y] = discCoord(pointCoord);
	return normalize([x, y, Math.sqrt(Math.max(1 - x * x - y * y, 0))]);
}

/**
 * The nearest texel of an RGBA8 texture at the sprite's pointCoord. `data` is in
 * upload order (row 0 = v 0, the bottom, as for a DataTexture with flipY false);
 * the sprite shows v = 1 at its top: uv = (pc.x, 1 − pc.y), as X_ITE does.
 * @param {{ width: number, height: number, data: ArrayLike<number>, srgb?: boolean }} texture
 */
export function sampleSprite(texture, pointCoord) {
	const u = pointCoord[0];
	const v = 1 - pointCoord[1];
	const column = Math.min(Math.max(Math.floor(u * texture.width), 0), texture.width - 1);
	const row = Math.min(Math.max(Math.floor(v * texture.height), 0), texture.height - 1);
	const i = (row * texture.width + column) * 4;
	const bytes = [0, 1, 2, 3].map((k) => texture.data[i + k] / 255);
	const decode = texture.srgb ? srgbToLinear : (c) => c;
	return [decode(bytes[0]), decode(bytes[1]), decode(bytes[2]), bytes[3]];
}

/**
 * The colour one fragment of a splat gets, before output encoding.
 *
 * @param {object} params material state (linear colours):
 *   { color, emissive, specular: [r,g,b], shininess, ambientIntensity, opacity,
 *     lighting: 'unlit'|'sphere'|'normals', shape: 'square'|'round',
 *     colorMode, additiveColorMode, alphaTest }
 * @param {[number, number]} pointCoord gl_PointCoord
 * @param {object} [context] { vertexColor?: [r,g,b(,a)] (linear), texture? (see sampleSprite),
 *   normal?: eye-space normal (lighting 'normals'), viewDirection?: towards the eye (default +z),
 *   viewPosition?: the point in eye space (for point and spot lights),
 *   lights?: see incidentLight (color = colour × intensity), ambientLight?: [r,g,b],
 *   pointSize?: the splat's size in device pixels (round splats under √2 px keep their centre fragment) }
 * @returns {{ discarded: true } | { discarded: false, rgba: number[] }}
 */
export function fragmentColor(params, pointCoord, context = {}) {
	const [x, y] = discCoord(pointCoord);
	if (params.shape === 'round' && x * x + y * y > roundLimit2(context.pointSize ?? Infinity))
		return { discarded: true };

	const lit = params.lighting === 'sphere' || params.lighting === 'normals';
	const surface = surfaceColor(params, pointCoord, context, lit);
	if (params.alphaTest > 0 && surface[3] < params.alphaTest) return { discarded: true };
	if (!lit) return { discarded: false, rgba: surface };

	const viewDirection = context.viewDirection ?? [0, 0, 1];
	const normal =
		params.lighting === 'sphere'
			? sphereNormal(pointCoord)
			: normalizeOr(context.normal ?? [0, 0, 0], viewDirection);
	const rgb = blinnPhong(params, surface, normal, viewDirection, context);
	return { discarded: false, rgba: [...rgb, surface[3]] };
}

/** The point colour (vertex colour, else diffuse when lit, else emissive) combined with the texture. */
function surfaceColor(params, pointCoord, context, lit) {
	const base = context.vertexColor ?? (lit ? params.color : params.emissive);
	const point = [base[0], base[1], base[2], (base[3] ?? 1) * params.opacity];
	if (!context.texture) return point;
	const texel = sampleSprite(context.texture, pointCoord);
	switch (params.colorMode ?? 'TEXTURE_AND_POINT_COLOR') {
		case 'POINT_COLOR': // RGB from the point, alpha from the texture (the draft's rule)
			return [point[0], point[1], point[2], point[3] * texel[3]];
		case 'TEXTURE_COLOR': // the texture alone; the material's opacity still applies
			return [texel[0], texel[1], texel[2], texel[3] * params.opacity];
		default:
			if (params.additiveColorMode) {
				// The draft's rule: add RGB (clamped to 1), multiply alpha.
				return [0, 1, 2].map((k) => Math.min(point[k] + texel[k], 1)).concat(point[3] * texel[3]);
			}
			return point.map((p, k) => p * texel[k]); // final X3D 4 and the thesis: modulate
	}
}

/**
 * X3D's lighting equation: emissive + ambient·diffuse·ambientIntensity
 * + Σ light·(diffuse·max(N·L, 0) + specular·max(N·H, 0)^(shininess·128)).
 * The ambient light stands for Σ ambientIntensity_i·colour_i of X3D's lights.
 *
 * Light colours arrive in three.js's units (colour × intensity of the three.js
 * light), where a Lambert surface shows albedo·E/π: a three.js light of
 * intensity π is X3D's intensity 1. So every light term is divided by π, and
 * points lit by a scene's lights match the meshes three.js lights beside them.
 */
export function blinnPhong(params, surface, normal, viewDirection, context) {
	const ambient = context.ambientLight ?? [0, 0, 0];
	const rgb = [0, 1, 2].map(
		(k) => params.emissive[k] + (ambient[k] / Math.PI) * surface[k] * params.ambientIntensity,
	);
	for (const light of context.lights ?? []) {
		const { direction, color } = incidentLight(light, context.viewPosition ?? [0, 0, 0]);
		const nDotL = Math.max(dot(normal, direction), 0);
		const specular = specularFactor(params.shininess, normal, direction, viewDirection);
		for (let k = 0; k < 3; k++) {
			rgb[k] += (color[k] / Math.PI) * (surface[k] * nDotL + params.specular[k] * specular);
		}
	}
	return rgb;
}

/**
 * The direction towards a light and its colour at the point (eye space), with
 * three.js's falloff for point and spot lights (the point's centre stands for the
 * whole splat). Lights: { direction, color } (directional), { type: 'point',
 * position, color, distance, decay }, or { type: 'spot', position, direction,
 * color, distance, decay, coneCos, penumbraCos } as three.js's uniforms hold them.
 */
export function incidentLight(light, viewPosition) {
	if (!light.type || light.type === 'directional') return light;
	const toLight = [0, 1, 2].map((k) => light.position[k] - viewPosition[k]);
	const distance = Math.hypot(...toLight);
	const direction = distance > 0 ? toLight.map((c) => c / distance) : [0, 0, 1];
	let falloff = distanceFalloff(distance, light.distance, light.decay);
	if (light.type === 'spot') {
		falloff *= coneFalloff(light.coneCos, light.penumbraCos, dot(direction, light.direction));
	}
	return { direction, color: light.color.map((c) => c * falloff) };
}

/** three.js's getDistanceAttenuation; decay 0 means no falloff. */
export function distanceFalloff(distance, cutoffDistance, decay) {
	let falloff = 1 / Math.max(decay > 0 ? Math.pow(distance, decay) : 1, 0.01);
	if (cutoffDistance > 0) falloff *= clamp01(1 - Math.pow(distance / cutoffDistance, 4)) ** 2;
	return falloff;
}

/** three.js's smoothstep spot cone, a step when the penumbra is 0. */
export function coneFalloff(coneCos, penumbraCos, angleCos) {
	if (!(penumbraCos > coneCos)) return angleCos >= coneCos ? 1 : 0;
	const t = clamp01((angleCos - coneCos) / (penumbraCos - coneCos));
	return t * t * (3 - 2 * t);
}

/**
 * max(N·H, 0)^(shininess·128) with pow(0, 0) taken as 1 (shininess 0 means a flat
 * specular term), and 0 when L = −V leaves the half vector undefined.
 */
export function specularFactor(shininess, normal, lightDirection, viewDirection) {
	const sum = [0, 1, 2].map((k) => lightDirection[k] + viewDirection[k]);
	const length = Math.hypot(...sum);
	if (length < 1e-6) return 0;
	const nDotH = Math.max(dot(normal, sum) / length, 0);
	return shininess > 0 ? Math.pow(nDotH, shininess * 128) : 1;
}

/**
 * depth 'sphere': the splat is a sphere of radius `radius` (eye units) around
 * eyeCenter; a fragment's depth is that of the sphere's front surface under it
 * (the screen plane through the centre outside the disc). Window depth in [0, 1]
 * for a column-major projection matrix and glDepthRange(0, 1).
 */
export function sphereFragmentDepth(projection, eyeCenter, radius, pointCoord) {
	const [x, y] = discCoord(pointCoord);
	const z = Math.sqrt(Math.max(1 - x * x - y * y, 0));
	const eye = [eyeCenter[0] + radius * x, eyeCenter[1] + radius * y, eyeCenter[2] + radius * z, 1];
	const clipZ = eye.reduce((sum, e, i) => sum + projection[i * 4 + 2] * e, 0);
	const clipW = eye.reduce((sum, e, i) => sum + projection[i * 4 + 3] * e, 0);
	return 0.5 * (clipZ / clipW) + 0.5;
}

/**
 * The eye-space radius of a splat `deviceSize` pixels wide: half its size times the
 * eye-space height of one pixel at clip w, (2 / viewportHeight) · w / P[1][1].
 */
export function splatEyeRadius(deviceSize, clipW, projection, viewportHeight) {
	return (deviceSize * clipW) / (viewportHeight * projection[5]);
}

function clamp01(value) {
	return Math.min(Math.max(value, 0), 1);
}

function dot(a, b) {
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function normalize(v) {
	const length = Math.hypot(v[0], v[1], v[2]);
	return [v[0] / length, v[1] / length, v[2] / length];
}

/** normalize(v), or `fallback` for a zero (or non-finite) vector. */
function normalizeOr(v, fallback) {
	const length = Math.hypot(v[0], v[1], v[2]);
	return length > 1e-19 && Number.isFinite(length) ? normalize(v) : fallback;
}

// Attribute colours (attribute-colors.js, shaders/attribute_colors.glsl.js).
// Colours of palettes and gradients are sRGB in [0, 1]; the point colour is their
// linear decode. The oracle of the attribute-colour browser tests.

/**
 * A gradient's sRGB colour at t: piecewise linear between stops [[t, [r, g, b]], …]
 * (ascending), constant before the first and after the last.
 */
export function gradientColor(stops, t) {
	if (t <= stops[0][0]) return [...stops[0][1]];
	for (let i = 1; i < stops.length; i++) {
		const [a, ca] = stops[i - 1];
		const [b, cb] = stops[i];
		if (t <= b) {
			const f = b > a ? (t - a) / (b - a) : 1;
			return ca.map((c, k) => c + (cb[k] - c) * f);
		}
	}
	return [...stops[stops.length - 1][1]];
}

/**
 * Where a value falls on a gradient: clamp((value − min) / (max − min), 0, 1)^gamma.
 * max < min reverses the gradient; max = min is a step at min.
 */
export function scalarPosition(value, [min, max], gamma = 1) {
	const span = max - min;
	const t = Math.min(Math.max((value - min) * (span !== 0 ? 1 / span : 1e30), 0), 1);
	return gamma === 1 ? t : Math.pow(t, Math.max(gamma, 1e-3));
}

/** Elevation: the world position (float64) along the world axis. */
export function elevation(worldPosition, axis = [0, 1, 0]) {
	return worldPosition[0] * axis[0] + worldPosition[1] * axis[1] + worldPosition[2] * axis[2];
}

/**
 * The linear colour a point gets from an attribute: `srgb` (palette entry or
 * gradient colour, sRGB 0–1) decoded, blended with the point's own linear colour by `weight`.
 */
export function attributeColor(srgb, pointColor = [0, 0, 0], weight = 1) {
	return srgb.map((c, k) => pointColor[k] + (srgbToLinear(c) - pointColor[k]) * weight);
}

/** True when a point at a world position survives clipping planes (three's Plane: normal, constant). */
export function keptByClipping(worldPosition, planes, mode = 'inside') {
	if (planes.length === 0) return true;
	const inside = planes.every(
		({ normal, constant }) =>
			normal[0] * worldPosition[0] +
				normal[1] * worldPosition[1] +
				normal[2] * worldPosition[2] +
				constant >=
			0,
	);
	return mode === 'inside' ? inside : !inside;
}

/**
 * densitySize: the spacing of the finest drawn level at a point, walking the
 * drawn octree (`{ spacing, children: [{ octant, … }] }`) from its root cube down
 * the octants that hold `cubePosition` (the point in the root cube, [0, 1]³).
 */
export function drawnSpacing(tree, cubePosition) {
	return drawnNode(tree, cubePosition).spacing;
}

/** densitySize: the drawn octree's node whose region holds `cubePosition` (see drawnSpacing). */
export function drawnNode(tree, cubePosition) {
	let t = cubePosition.map((v) => Math.min(Math.max(v, 0), 1 - 1e-7));
	let node = tree;
	for (let depth = 0; depth < 24 && node.children?.length; depth++) {
		t = t.map((v) => v * 2);
		const upper = t.map((v) => (v >= 1 ? 1 : 0));
		t = t.map((v, k) => v - upper[k]);
		const octant = upper[0] * 4 + upper[1] * 2 + upper[2];
		const child = node.children.find((c) => c.octant === octant);
		if (!child) break;
		node = child;
	}
	return node;
}

/**
 * densitySize's splat in device pixels: max(PointProperties' size, min(scale ·
 * spacing · P[1][1] · viewportHeight / 2 / clipW, (1 + growthScale · (growth − 1)) ·
 * PointProperties' size, max · pixelRatio)), clamped to the device range (growth 0 or
 * none: no such limit).
 * `projection` is column-major (three.js's elements); clipW is 1 for orthographic cameras;
 * attenuatedSize is PointProperties' size in device pixels.
 */
export function densityPointSize(
	{
		spacing,
		scale = 2,
		projection,
		viewportHeight,
		clipW,
		attenuatedSize = 1,
		max = 64,
		pixelRatio = 1,
		growth = 0,
		growthScale = 1,
	},
	deviceRange = [1, Infinity],
) {
	let density = (scale * spacing * projection[5] * viewportHeight) / 2 / clipW;
	if (growth > 0) density = Math.min(density, (1 + growthScale * (growth - 1)) * attenuatedSize);
	density = Math.min(density, max * pixelRatio);
	return Math.min(Math.max(attenuatedSize, density, deviceRange[0]), deviceRange[1]);
}
