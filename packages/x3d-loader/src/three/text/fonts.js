// Which font face a FontStyle gets (family and style, 19775-1 15.4.1), and loading
// it: the bundled faces (./fonts/, three.js typeface data) by dynamic import, one
// chunk per face, so that an app bundles none of them and a scene loads only the
// faces it uses; or the app's own fonts (the loader's `fonts` option).
//
// X3D's families: SERIF (the default) → Droid Serif, SANS → Arimo, TYPEWRITER →
// Cousine. A family list is searched in order for the first available name (the
// app's fonts first, then the three generic names, in any case); when none is
// available, SERIF is used, with a warning (as the standard says). Styles: PLAIN,
// BOLD, ITALIC, BOLDITALIC; a family without an italic face gets its upright face
// sheared by OBLIQUE (Arimo's and Cousine's italics are close to obliques), one
// without a bold face its plain face, with a warning.

/** The slant of a synthesised italic: tan 12°. */
export const OBLIQUE = Math.tan((12 * Math.PI) / 180);

// Literal dynamic imports, so bundlers split each face into its own lazy chunk.
const BUNDLED = {
	SERIF: {
		PLAIN: () => import('./fonts/serif-plain.js'),
		BOLD: () => import('./fonts/serif-bold.js'),
		ITALIC: () => import('./fonts/serif-italic.js'),
		BOLDITALIC: () => import('./fonts/serif-bolditalic.js'),
	},
	SANS: {
		PLAIN: () => import('./fonts/sans-plain.js'),
		BOLD: () => import('./fonts/sans-bold.js'),
	},
	TYPEWRITER: {
		PLAIN: () => import('./fonts/typewriter-plain.js'),
		BOLD: () => import('./fonts/typewriter-bold.js'),
	},
};

/** X3D's generic family names. */
export const FAMILIES = Object.keys(BUNDLED);

/**
 * @typedef {object} Face  a font face ready for layout
 * @property {object} data  three.js typeface data: { resolution, ascender, descender, glyphs, kerning? }
 * @property {number} shear  0, or OBLIQUE for a synthesised italic
 * @property {string} family  the family name chosen
 * @property {string} style  the style drawn
 */

/**
 * The face for a FontStyle's family list and style.
 * @param {{ family: string[], style: string, node: object | null }} fontStyle  from readFontStyle
 * @param {Record<string, unknown> | undefined} appFonts  the loader's `fonts` option
 * @param {import('../BuildContext.js').BuildContext} context
 * @returns {Promise<Face>}
 */
export async function resolveFace({ family, style, node }, appFonts, context) {
	const warn = (message) => context.warn(node, message, { field: 'family' });
	const own = appFonts
		? new Map(Object.entries(appFonts).map(([k, v]) => [k.toUpperCase(), [k, v]]))
		: null;
	const names = family.map((name) => String(name).trim()).filter(Boolean);
	for (const name of names.length ? names : ['SERIF']) {
		const key = name.toUpperCase();
		if (own?.has(key)) {
			const [ownName, value] = own.get(key);
			const face = await appFace(ownName, value, style, context, warn);
			if (face) return face;
			continue;
		}
		if (BUNDLED[key]) return bundledFace(key, style, warn);
	}
	warn(`font family ${names.map((n) => `"${n}"`).join(', ')} is not available; SERIF is used`);
	return bundledFace('SERIF', style, warn);
}

/** Which of a family's faces draws `style`, and with what shear: [faceStyle, shear] or null. */
function pickStyle(available, style, family, warn) {
	if (available.has(style)) return [style, 0];
	const bold = style === 'BOLD' || style === 'BOLDITALIC';
	const italic = style === 'ITALIC' || style === 'BOLDITALIC';
	const upright = bold && available.has('BOLD') ? 'BOLD' : 'PLAIN';
	if (!available.has(upright)) return null;
	if (bold && upright !== 'BOLD')
		warn(`font family ${family} has no bold face; ${italic ? 'ITALIC' : 'PLAIN'} is drawn`);
	return [upright, italic ? OBLIQUE : 0];
}

async function bundledFace(family, style, warn) {
	const faces = BUNDLED[family];
	const [faceStyle, shear] = pickStyle(new Set(Object.keys(faces)), style, family, warn);
	const module = await faces[faceStyle]();
	return { data: normalise(module.default), shear, family, style };
}

/**
 * An app's font: a three.js `Font`, typeface data, or the URL of a typeface JSON
 * file — one for every style, or an object of them by style (PLAIN, BOLD, …).
 */
async function appFace(family, value, style, context, warn) {
	const byStyle = new Map();
	if (isFontValue(value)) byStyle.set('PLAIN', value);
	else
		for (const [name, face] of Object.entries(value ?? {}))
			if (isFontValue(face)) byStyle.set(name.toUpperCase(), face);
	const picked = pickStyle(new Set(byStyle.keys()), style, family, warn);
	if (!picked) {
		warn(`the loader's font "${family}" has no PLAIN face; skipped`);
		return null;
	}
	const [faceStyle, shear] = picked;
	try {
		const data = normalise(await fontData(byStyle.get(faceStyle), context));
		return { data, shear, family, style };
	} catch (error) {
		warn(
			`the loader's font "${family}" ${faceStyle} could not be used: ${error?.message ?? error}`,
		);
		return null;
	}
}

const isFontValue = (value) =>
	typeof value === 'string' ||
	(value && typeof value === 'object' && (value.isFont || value.glyphs));

/** Typeface JSON loaded by URL, once per loader and URL. */
const loaded = new WeakMap();

async function fontData(value, context) {
	if (typeof value !== 'string') return value.isFont ? value.data : value;
	let cache = loaded.get(context.loader);
	if (!cache) loaded.set(context.loader, (cache = new Map()));
	if (!cache.has(value)) {
		// The app's URL, as the app wrote it (not relative to the scene file).
		cache.set(
			value,
			context.fetchURL(value, 'text', { byApp: true }).then((text) => JSON.parse(text)),
		);
	}
	try {
		return await cache.get(value);
	} catch (error) {
		cache.delete(value);
		throw error;
	}
}

/** Typeface data checked once; ascender and descender from the bounding box where missing. */
const checked = new WeakMap();
function normalise(data) {
	if (checked.has(data)) return checked.get(data);
	if (!data || typeof data.glyphs !== 'object' || !(data.resolution > 0))
		throw new Error('not three.js typeface data (glyphs and resolution)');
	const ascender = Number.isFinite(data.ascender)
		? data.ascender
		: (data.boundingBox?.yMax ?? data.resolution);
	const descender = Number.isFinite(data.descender)
		? data.descender
		: (data.boundingBox?.yMin ?? 0);
	const face =
		ascender === data.ascender && descender === data.descender
			? data
			: { ...data, ascender, descender };
	if (!(face.ascender > face.descender)) throw new Error('its ascender is not above its descender');
	checked.set(data, face);
	return face;
}
