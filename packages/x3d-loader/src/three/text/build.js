// A Text node's geometry (19775-1, 15.4.2): its lines laid out in its FontStyle's
// face and drawn flat. Imported by the Text handler on demand, so scenes without
// Text load neither this nor any font.
import { layoutText } from './layout.js';
import { resolveFace } from './fonts.js';
import { BEYOND_SINGLE_PRECISION, textGeometry } from './geometry.js';
import { readFontStyle } from './style.js';

/**
 * @param {import('../../core/node.js').X3DNode} node  a Text node
 * @param {import('../BuildContext.js').BuildContext} context
 * @returns {Promise<import('../BuildContext.js').GeometryPart | null>}
 */
export async function buildText(node, context) {
	// Each string is a line. A newline inside one does not start another (X3D has one
	// string per line; Castle Game Engine, FreeWRL and X_ITE draw it as a glyph too).
	const lines = [...node.fields.string];
	if (!lines.some((line) => line.length > 0)) return null; // valid X3D: nothing to draw
	const style = readFontStyle(node.fields.fontStyle, context);
	const face = await resolveFace(style, context.options.fonts, context);

	let maxExtent = node.fields.maxExtent;
	if (!(maxExtent >= 0)) {
		context.warn(node, `maxExtent ${maxExtent} is negative; no limit is used`, {
			field: 'maxExtent',
		});
		maxExtent = 0;
	}
	const length = Array.from(node.fields.length, (value) => (value >= 0 ? value : 0));
	if (length.some((value, i) => value !== node.fields.length[i]))
		context.warn(node, 'negative lengths are read as 0 (the natural length)', { field: 'length' });

	const glyphs = face.data.glyphs;
	const missing = new Set();
	const glyphOf = (char) => {
		if (glyphs[char]) return char;
		missing.add(char);
		return glyphs['?'] ? '?' : null;
	};
	const layout = layoutText(lines, style, face.data, { length, maxExtent, glyphOf });
	if (missing.size) warnMissing(node, missing, face, context);
	const geometry = textGeometry(layout, face, style.size);
	if (geometry === BEYOND_SINGLE_PRECISION) {
		// Sizes, lengths and extents each finite, whose product is not (size 3e38 × a glyph's
		// width; a length of 2 for a line of size 1e-45, whose texture coordinates are length / size).
		context.warn(
			node,
			`size ${style.size} with these lengths puts the glyphs or their texture coordinates beyond single precision; left out`,
		);
		return null;
	}
	if (!geometry) return null;
	geometry.userData.text = textOutputs(layout, style, face);
	return {
		geometry,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: node.fields.solid === true,
	};
}

/** X3D's output fields of Text (origin, textBounds, lineBounds) and the face drawn. */
function textOutputs(layout, style, face) {
	const { min, max } = layout.ink ?? layout.bounds; // as X_ITE: the ink of horizontal text
	const k = style.size / face.data.resolution;
	const thickness = style.horizontal ? (face.data.ascender - face.data.descender) * k : style.size;
	return {
		origin: [min[0], max[1], 0],
		textBounds: [max[0] - min[0], max[1] - min[1]],
		lineBounds: layout.lines.map(({ length }) =>
			style.horizontal ? [length, thickness] : [thickness, length],
		),
		family: face.family,
		style: face.style,
		fontName: face.data.familyName ?? '',
		synthesizedItalic: face.shear !== 0,
	};
}

/** One warning per Text node naming the characters its font lacks (drawn as '?'). */
function warnMissing(node, missing, face, context) {
	const chars = [...missing];
	const code = (c) => `U+${c.codePointAt(0).toString(16).toUpperCase().padStart(4, '0')}`;
	const control = (c) =>
		c.codePointAt(0) < 0x20 || (c.codePointAt(0) >= 0x7f && c.codePointAt(0) < 0xa0);
	const list = chars.slice(0, 8).map((c) => (control(c) ? code(c) : `'${c}' (${code(c)})`));
	const more = chars.length > 8 ? ` and ${chars.length - 8} more` : '';
	const newline = chars.some((c) => c === '\n' || c === '\r')
		? ' (a newline inside a string does not start a line: X3D has one string per line)'
		: '';
	context.warn(
		node,
		`${list.join(', ')}${more} not in the font ${face.data.familyName ?? face.family}; drawn as '?'${newline}`,
		{ field: 'string' },
	);
}
