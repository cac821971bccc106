// X3D's text layout (19775-1, 15.2.2 and FontStyle 15.4.1), without three.js:
// where each glyph of each line goes, from the font's advance widths, kerning
// and ascent/descent. The geometry (text/geometry.js) places the glyphs' outlines
// where this puts them; tests check it against the font's numbers.
//
// Conventions (the standard leaves the exact extent of a line open; these are
// typographic boxes, so a line's edges do not depend on which glyphs it holds):
// - Horizontal text: a line's major extent runs from the pen's start to its end
//   (the sum of advances and kerning); its minor extent from the font's descender
//   to its ascender around the baseline. Baselines are size · spacing apart.
// - Vertical text: each character takes an em cell (size × size) along the column,
//   its baseline dividing the cell in the font's ascent : descent ratio, its advance
//   box centred on the column's centre line; columns are size wide and their centre
//   lines size · spacing apart.
// - `length` scales a line along its major direction to that length (0: natural);
//   `maxExtent` then scales all lines by one factor when the longest exceeds it
//   ("limits and compresses all of the text strings").

/** Justification values, normalised: BEGIN, FIRST, MIDDLE, END. */
export const JUSTIFY = ['BEGIN', 'FIRST', 'MIDDLE', 'END'];

/**
 * @typedef {object} TextStyle  FontStyle's values, checked (text/style.js)
 * @property {number} size
 * @property {number} spacing
 * @property {boolean} horizontal
 * @property {boolean} leftToRight
 * @property {boolean} topToBottom
 * @property {[string, string]} justify  [major, minor]
 */

/**
 * @typedef {object} PlacedGlyph  one glyph: its outline point (gx, gy) in font units
 *   goes to (x + (gx + shear·gy)·scaleX, y + gy·scaleY)
 * @property {string} char
 * @property {number} line  index of its line
 * @property {number} x
 * @property {number} y
 * @property {number} scaleX
 * @property {number} scaleY
 */

/**
 * Lays out lines of text.
 * @param {string[]} lines  one string per line (Text's strings, split at newlines)
 * @param {TextStyle} style
 * @param {{ resolution: number, ascender: number, descender: number, glyphs: Record<string, { ha: number }>, kerning?: Record<string, number> }} font
 *   three.js typeface data (kerning: optional pairs of characters → font units)
 * @param {{ length?: ArrayLike<number>, maxExtent?: number, glyphOf?: (char: string) => string | null }} [options]
 *   glyphOf maps a character to the one drawn (a fallback for missing ones), or null to skip it
 * @returns {{ glyphs: PlacedGlyph[], lines: { length: number, scale: number, start: number[], end: number[] }[], bounds: { min: number[], max: number[] } | null }}
 *   per line its length after scaling and the two ends of its major extent; bounds of all line boxes
 */
export function layoutText(lines, style, font, options = {}) {
	const { size, spacing, horizontal, leftToRight, topToBottom } = style;
	const [major, minor] = style.justify;
	const k = size / font.resolution;
	const ascent = font.ascender * k;
	const descent = font.descender * k; // negative below the baseline
	const glyphOf = options.glyphOf ?? ((char) => (font.glyphs[char] ? char : null));
	const kerning = font.kerning ?? null;

	// Characters of each line in the order drawn along the major direction
	// (reversed for right-to-left or bottom-to-top), and each line's natural length.
	const forward = horizontal ? leftToRight : topToBottom;
	const runs = lines.map((text) => {
		const chars = [];
		for (const char of text) {
			const glyph = glyphOf(char);
			if (glyph !== null) chars.push(glyph);
		}
		if (!forward) chars.reverse();
		const advances = chars.map((char, i) => {
			if (!horizontal) return size;
			const next = chars[i + 1];
			const kern = next !== undefined && kerning ? (kerning[char + next] ?? 0) : 0;
			return (font.glyphs[char].ha + kern) * k;
		});
		const natural = advances.reduce((sum, a) => sum + a, 0);
		return { chars, advances, natural };
	});

	// Per-line scale: length first, then maxExtent over all lines.
	const lengths = options.length ?? [];
	const scales = runs.map(({ natural }, i) => {
		const wanted = i < lengths.length ? lengths[i] : 0;
		return wanted > 0 && natural > 0 ? wanted / natural : 1;
	});
	const maxExtent = options.maxExtent ?? 0;
	if (maxExtent > 0) {
		const longest = Math.max(0, ...runs.map(({ natural }, i) => natural * scales[i]));
		if (longest > maxExtent)
			for (let i = 0; i < scales.length; i++) scales[i] *= maxExtent / longest;
	}

	// Where each line's reference line lies across the major direction (baselines of
	// horizontal text, centre lines of columns), before the minor alignment.
	const pitch = size * spacing;
	const across = runs.map((_, i) => {
		if (horizontal) return topToBottom ? -i * pitch : i * pitch;
		return leftToRight ? i * pitch : -i * pitch;
	});
	// The line box across the major direction, relative to its reference line.
	const [low, high] = horizontal ? [descent, ascent] : [-size / 2, size / 2];
	const minorShift = minorOffset(
		minor,
		across,
		low,
		high,
		horizontal ? topToBottom : leftToRight,
		horizontal,
	);

	// The major direction: +x for horizontal text, −y for vertical (down the column).
	// The start of a line's drawn extent along it, from the justification: `forward`
	// lines begin at their start edge, reversed ones at their end edge.
	const glyphs = [];
	const placed = [];
	const boxes = [];
	runs.forEach(({ chars, advances, natural }, line) => {
		const scale = scales[line];
		const extent = natural * scale;
		const edge = majorStart(major, extent, forward); // along the drawn direction (left→right, top→bottom)
		const reference = across[line] + minorShift;
		let pen = edge;
		chars.forEach((char, i) => {
			const advance = advances[i] * scale;
			if (horizontal) {
				glyphs.push({ char, line, x: pen, y: reference, scaleX: k * scale, scaleY: k });
			} else {
				const cellTop = -pen; // cell i spans [cellTop − advance, cellTop] in y
				const baseline = cellTop - advance * (ascent / (ascent - descent));
				const width = font.glyphs[char].ha * k;
				glyphs.push({
					char,
					line,
					x: reference - width / 2,
					y: baseline,
					scaleX: k,
					scaleY: k * scale,
				});
			}
			pen += advance;
		});
		const start = horizontal ? [edge, reference] : [reference, -edge];
		const end = horizontal ? [edge + extent, reference] : [reference, -(edge + extent)];
		placed.push({ length: extent, scale, start, end });
		boxes.push(
			horizontal
				? [edge, reference + low, edge + extent, reference + high]
				: [reference + low, -(edge + extent), reference + high, -edge],
		);
	});
	let bounds = null;
	for (const [x0, y0, x1, y1] of boxes) {
		if (!bounds) bounds = { min: [x0, y0], max: [x1, y1] };
		bounds.min[0] = Math.min(bounds.min[0], x0);
		bounds.min[1] = Math.min(bounds.min[1], y0);
		bounds.max[0] = Math.max(bounds.max[0], x1);
		bounds.max[1] = Math.max(bounds.max[1], y1);
	}
	return { glyphs, lines: placed, bounds };
}

/**
 * Where a line of drawn length `extent` starts along the drawn direction (left to
 * right, or top to bottom as a distance down), so that the justified edge is at 0.
 * BEGIN and FIRST put the line's start edge at 0 — its left edge for left-to-right
 * text, its right edge for right-to-left — and END its end edge.
 */
function majorStart(major, extent, forward) {
	if (major === 'MIDDLE') return -extent / 2;
	const atStart = major === 'END' ? !forward : forward;
	return atStart ? 0 : -extent;
}

/**
 * The shift across the lines that the minor justification asks for (15.4.1,
 * Tables 15.3 and 15.5): `lines[i]` is the reference line of line i (baseline or
 * column centre) and [low, high] its box around it, `advancing` FontStyle's
 * topToBottom for horizontal text and leftToRight for vertical text.
 */
function minorOffset(minor, lines, low, high, advancing, horizontal) {
	const first = lines[0] ?? 0;
	const last = lines[lines.length - 1] ?? 0;
	// For horizontal text the lines advance down (−y) when topToBottom; for vertical
	// text to the right (+x) when leftToRight. `lead` is the first line's leading
	// edge (where the block begins), `trail` the last line's trailing edge.
	const down = horizontal ? advancing : !advancing;
	const lead = down ? first + high : first + low;
	const trail = down ? last + low : last + high;
	switch (minor) {
		case 'FIRST':
			// Horizontal: the first baseline at 0. Vertical text has no baseline: as BEGIN.
			return horizontal ? -first : -lead;
		case 'BEGIN':
			return -lead;
		case 'END':
			return -trail;
		case 'MIDDLE': {
			const top = Math.max(...lines) + high;
			const bottom = Math.min(...lines) + low;
			return -(top + bottom) / 2;
		}
		default:
			return -first;
	}
}
