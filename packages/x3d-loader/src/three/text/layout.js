// X3D's text layout (19775-1, 15.2.2 and FontStyle 15.4.1), without three.js:
// where each glyph of each line goes, from the font's advance widths, kerning
// and ascent/descent. The geometry (text/geometry.js) places the glyphs' outlines
// where this puts them; tests check it against the font's numbers.
//
// Conventions (the standard names a line's "edges" and the text block's centre
// without saying how they are measured; X_ITE's reading is followed, so that text
// lands where it draws it):
// - Horizontal text: baselines are size · spacing apart. Along a line, BEGIN and
//   FIRST put the pen's start at x = 0 (its left end, or its right end for
//   right-to-left text), MIDDLE the centre of the line's ink, END the ink edge of
//   its last glyph. Across the lines, FIRST puts the first baseline at y = 0, and
//   BEGIN, MIDDLE and END the leading edge, centre and trailing edge of the ink of
//   all lines. Lines without ink use their typographic box: the advances along,
//   the font's descender to ascender across.
// - Vertical text: each character takes an em cell (size × size) along the column,
//   its baseline dividing the cell in the font's ascent : descent ratio, its advance
//   box centred on the column's centre line; columns are size wide and their centre
//   lines size · spacing apart; justification uses these cells and columns.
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
 * @returns {{ glyphs: PlacedGlyph[], lines: { length: number, scale: number, start: number[], end: number[] }[], bounds: { min: number[], max: number[] } | null, ink: { min: number[], max: number[] } | null }}
 *   per line its length after scaling and the two ends of its major extent; the
 *   bounds of all line boxes, and of the ink of horizontal text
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
		return { chars, advances, natural, ink: horizontal ? lineInk(font, chars, advances, k) : null };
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
	// horizontal text, centre lines of columns), before the minor alignment, and the
	// extent across of each line: its ink, or its typographic box.
	const pitch = size * spacing;
	const across = runs.map((_, i) => {
		if (horizontal) return topToBottom ? -i * pitch : i * pitch;
		return leftToRight ? i * pitch : -i * pitch;
	});
	const [low, high] = horizontal ? [descent, ascent] : [-size / 2, size / 2];
	const inked = horizontal && runs.some((run) => run.ink);
	const spans = runs.map((run, i) =>
		inked
			? run.ink && [across[i] + run.ink.yMin, across[i] + run.ink.yMax]
			: [across[i] + low, across[i] + high],
	);
	const minorShift = minorOffset(
		minor,
		across[0] ?? 0,
		spans.filter(Boolean),
		horizontal ? topToBottom : leftToRight,
		horizontal,
	);

	// The major direction: +x for horizontal text, −y for vertical (down the column).
	const glyphs = [];
	const placed = [];
	const boxes = [];
	let ink = null;
	runs.forEach(({ chars, advances, natural, ink: lineInkBox }, line) => {
		const scale = scales[line];
		const extent = natural * scale;
		// Where the line starts along the drawn direction (left→right, top→bottom).
		const edge = majorStart(
			major,
			extent,
			forward,
			lineInkBox && [lineInkBox.xMin * scale, lineInkBox.xMax * scale],
		);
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
		if (lineInkBox) {
			ink = grow(ink, [
				edge + lineInkBox.xMin * scale,
				reference + lineInkBox.yMin,
				edge + lineInkBox.xMax * scale,
				reference + lineInkBox.yMax,
			]);
		}
	});
	let bounds = null;
	for (const box of boxes) bounds = grow(bounds, box);
	return { glyphs, lines: placed, bounds, ink };
}

function grow(bounds, [x0, y0, x1, y1]) {
	if (!bounds) return { min: [x0, y0], max: [x1, y1] };
	bounds.min[0] = Math.min(bounds.min[0], x0);
	bounds.min[1] = Math.min(bounds.min[1], y0);
	bounds.max[0] = Math.max(bounds.max[0], x1);
	bounds.max[1] = Math.max(bounds.max[1], y1);
	return bounds;
}

/** The ink box of a horizontal line (unscaled, from its pen start and baseline), or null. */
function lineInk(font, chars, advances, k) {
	/** @type {{ min: number[], max: number[] } | null} */
	let box = null;
	let pen = 0;
	chars.forEach((char, i) => {
		const g = glyphInk(font, char);
		if (g) box = grow(box, [pen + g.xMin * k, g.yMin * k, pen + g.xMax * k, g.yMax * k]);
		pen += advances[i];
	});
	return box && { xMin: box.min[0], yMin: box.min[1], xMax: box.max[0], yMax: box.max[1] };
}

/** glyphs object → Map(char → ink box in font units | null). */
const inks = new WeakMap();

/**
 * A glyph's ink box in font units: the extremes of its outline's points (TrueType
 * outlines have points at their extremes), or null for a glyph without outline.
 */
function glyphInk(font, char) {
	let byChar = inks.get(font.glyphs);
	if (!byChar) inks.set(font.glyphs, (byChar = new Map()));
	if (byChar.has(char)) return byChar.get(char);
	const tokens = (font.glyphs[char]?.o ?? '').split(' ');
	let box = null;
	for (let i = 0; i < tokens.length;) {
		const pairs = PAIRS[tokens[i++]];
		if (!pairs) continue;
		for (let j = 0; j < pairs; j++, i += 2) {
			const x = +tokens[i];
			const y = +tokens[i + 1];
			box = grow(box, [x, y, x, y]);
		}
	}
	const ink = box && { xMin: box.min[0], yMin: box.min[1], xMax: box.max[0], yMax: box.max[1] };
	byChar.set(char, ink);
	return ink;
}
const PAIRS = { m: 1, l: 1, q: 2, b: 3 };

/**
 * Where a line of drawn length `extent` starts along the drawn direction (left to
 * right, or top to bottom as a distance down), so that the justified point is at 0:
 * BEGIN and FIRST its start (the left end of left-to-right text, the right end of
 * right-to-left text), MIDDLE the centre of its ink `[inkStart, inkEnd]` (relative
 * to the start, scaled; the whole extent without ink), END the ink edge at its end.
 */
function majorStart(major, extent, forward, ink) {
	const [inkStart, inkEnd] = ink ?? [0, extent];
	if (major === 'MIDDLE') return -(inkStart + inkEnd) / 2;
	if (major === 'END') return forward ? -inkEnd : -inkStart;
	return forward ? 0 : -extent;
}

/**
 * The shift across the lines that the minor justification asks for (15.4.1,
 * Tables 15.3 and 15.5): `first` is the first line's reference line (baseline or
 * column centre), `spans` the extents across of the lines (ink, or boxes),
 * `advancing` FontStyle's topToBottom for horizontal text and leftToRight for
 * vertical text.
 */
function minorOffset(minor, first, spans, advancing, horizontal) {
	if (spans.length === 0) return -first;
	const low = Math.min(...spans.map(([a]) => a));
	const high = Math.max(...spans.map(([, b]) => b));
	// Lines advance towards −y (horizontal, topToBottom) or −x (vertical, right to left):
	// the block then begins at its high side.
	const down = horizontal ? advancing : !advancing;
	const lead = down ? high : low;
	const trail = down ? low : high;
	switch (minor) {
		case 'FIRST':
			// Horizontal: the first baseline at 0. Vertical text has no baseline: as BEGIN.
			return horizontal ? -first : -lead;
		case 'BEGIN':
			return -lead;
		case 'END':
			return -trail;
		case 'MIDDLE':
			return -(low + high) / 2;
		default:
			return -first;
	}
}
