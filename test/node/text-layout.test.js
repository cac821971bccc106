// Text and FontStyle (19775-1, clause 15): the layout against numbers computed
// here from the font's advance widths, kerning and ascent/descent — a made-up
// font with round metrics (test/fixtures/text/boxes.typeface.json) and the bundled
// Droid Serif — and the loader's Text geometry, fonts, warnings and materials.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DoubleSide, FrontSide, Mesh } from 'three';
import { Font } from 'three/examples/jsm/loaders/FontLoader.js';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';
import { layoutText } from '../../packages/x3d-loader/src/three/text/layout.js';
import { OBLIQUE } from '../../packages/x3d-loader/src/three/text/fonts.js';
import droidSerif from '../../packages/x3d-loader/src/three/text/fonts/serif-plain.js';

const fixtures = fileURLToPath(new URL('../fixtures/text/', import.meta.url));
const boxes = JSON.parse(readFileSync(`${fixtures}boxes.typeface.json`, 'utf8'));

const style = (overrides = {}) => ({
	size: 1,
	spacing: 1,
	horizontal: true,
	leftToRight: true,
	topToBottom: true,
	justify: ['BEGIN', 'FIRST'],
	...overrides,
});
const close = (actual, expected, digits = 9) => expect(actual).toBeCloseTo(expected, digits);

describe('text layout (made-up font: A 600, B 400, space 250 units of 1000, AB kerned −100, ascent 800, descent −200)', () => {
	it('places glyphs at their advances with kerning, baselines size·spacing apart (FIRST: first baseline at 0)', () => {
		const { glyphs, lines } = layoutText(['AB A', 'BA'], style({ size: 2, spacing: 1.5 }), boxes);
		const k = 2 / 1000;
		// Line 0: A at 0, B at (600 − 100)k, space at +400k, A at +250k.
		expect(glyphs.filter((g) => g.line === 0).map((g) => g.char)).toEqual(['A', 'B', ' ', 'A']);
		const xs = glyphs.filter((g) => g.line === 0).map((g) => g.x);
		[0, 500 * k, 900 * k, 1150 * k].forEach((x, i) => close(xs[i], x));
		close(lines[0].length, 1750 * k);
		// Line 1: baseline at −size·spacing = −3; B then A (no BA kerning).
		const second = glyphs.filter((g) => g.line === 1);
		close(second[0].y, -3);
		close(second[1].x, 400 * k);
		close(lines[1].length, 1000 * k);
		for (const g of glyphs) {
			close(g.scaleX, k);
			close(g.scaleY, k);
		}
	});

	it('justifies along the line: BEGIN and FIRST at the pen’s start, MIDDLE at the ink’s centre, END at its right edge', () => {
		// "AB": A's ink [0.05, 0.55], B from the kerned 0.5: [0.55, 0.85].
		const start = (major) =>
			layoutText(['AB'], style({ justify: [major, 'FIRST'] }), boxes).lines[0].start[0];
		close(start('BEGIN'), 0);
		close(start('FIRST'), 0);
		close(start('MIDDLE'), -(0.05 + 0.85) / 2);
		close(start('END'), -0.85);
		// A line without ink (spaces) uses its advances: [0, 0.5].
		close(
			layoutText(['  '], style({ justify: ['MIDDLE', 'FIRST'] }), boxes).lines[0].start[0],
			-0.25,
		);
	});

	it('justifies across the lines: FIRST at the first baseline, BEGIN, MIDDLE and END at the top, centre and bottom of the ink', () => {
		const baselines = (minor, topToBottom = true) =>
			layoutText(
				['A', 'A', 'A'],
				style({ justify: ['BEGIN', minor], spacing: 2, topToBottom }),
				boxes,
			).glyphs.map((g) => g.y);
		// Baselines 2 apart, A's ink 0..0.7 above each.
		expect(baselines('FIRST')).toEqual([0, -2, -4]);
		baselines('BEGIN').forEach((y, i) => close(y, -0.7 - 2 * i));
		baselines('END').forEach((y, i) => close(y, 4 - 2 * i));
		// Ink from 0.7 (top of the first) to −4 (bottom of the last): centre −1.65.
		baselines('MIDDLE').forEach((y, i) => close(y, 1.65 - 2 * i));
		// topToBottom FALSE: lines go up; BEGIN puts the ink's bottom (the first line's) at 0, END its top.
		expect(baselines('FIRST', false)).toEqual([0, 2, 4]);
		baselines('BEGIN', false).forEach((y, i) => close(y, 2 * i));
		baselines('END', false).forEach((y, i) => close(y, -4.7 + 2 * i));
		// Empty lines only: their typographic boxes (descent −0.2 to ascent 0.8) are used.
		close(
			layoutText(['', ''], style({ justify: ['BEGIN', 'MIDDLE'] }), boxes).lines[0].start[1],
			0.5 - 0.3,
		);
	});

	it('leftToRight FALSE draws characters from right to left, BEGIN at the right edge', () => {
		const { glyphs, lines } = layoutText(['AB'], style({ leftToRight: false }), boxes);
		// Drawn order B, A (no BA kerning): B at −1.0, A at −0.6; the line is [−1, 0].
		expect(glyphs.map((g) => g.char)).toEqual(['B', 'A']);
		close(glyphs[0].x, -1.0);
		close(glyphs[1].x, -0.6);
		close(lines[0].start[0], -1);
		close(lines[0].end[0], 0);
		// END: the ink's left edge (B's, 0.05 into its advance) at 0.
		const end = layoutText(['AB'], style({ leftToRight: false, justify: ['END', 'FIRST'] }), boxes);
		close(end.glyphs[0].x, -0.05);
	});

	it('length scales each line along its direction to that length; 0 or missing keeps it', () => {
		const { glyphs, lines } = layoutText(['AB', 'AB', 'AB'], style(), boxes, { length: [3, 0] });
		// "AB" is 0.9 long (600 − 100 + 400 units).
		close(lines[0].length, 3);
		close(lines[0].scale, 3 / 0.9);
		close(glyphs[1].x, 0.5 * (3 / 0.9)); // B after the kerned A, stretched
		close(glyphs[1].scaleX, 3 / 0.9 / 1000);
		close(glyphs[1].scaleY, 1 / 1000);
		close(lines[1].length, 0.9);
		close(lines[2].length, 0.9);
	});

	it('maxExtent compresses all lines by one factor when the longest exceeds it, else nothing', () => {
		// Natural lengths 1.75 ("AB A") and 0.6 ("A").
		const squeezed = layoutText(['AB A', 'A'], style(), boxes, { maxExtent: 0.7 });
		close(squeezed.lines[0].length, 0.7);
		close(squeezed.lines[1].length, 0.6 * (0.7 / 1.75));
		const loose = layoutText(['AB A', 'A'], style(), boxes, { maxExtent: 2 });
		close(loose.lines[0].length, 1.75);
		// After length: a line stretched to 3 is then held to 2.
		const both = layoutText(['A'], style(), boxes, { length: [3], maxExtent: 2 });
		close(both.lines[0].length, 2);
	});

	it('vertical text: em cells down the column, baseline at the ascent share of the cell, columns size·spacing apart', () => {
		const size = 2;
		const { glyphs, lines } = layoutText(
			['AB', 'A'],
			style({ horizontal: false, size, spacing: 1.5 }),
			boxes,
		);
		const k = size / 1000;
		const baselineInCell = size * (800 / 1000); // ascent / (ascent − descent) of the cell
		// Column 0: centre line at x = size/2 (BEGIN: its left edge at 0); A then B going down.
		close(glyphs[0].x, size / 2 - (600 * k) / 2);
		close(glyphs[0].y, -baselineInCell);
		close(glyphs[1].x, size / 2 - (400 * k) / 2);
		close(glyphs[1].y, -size - baselineInCell);
		// Column 1 at +size·spacing.
		close(glyphs[2].x, size / 2 + 3 - (600 * k) / 2);
		close(lines[0].length, 2 * size);
		// topToBottom FALSE, BEGIN: characters go up from y = 0, the first at the bottom.
		const up = layoutText(['AB'], style({ horizontal: false, size, topToBottom: false }), boxes);
		expect(up.glyphs.map((g) => g.char)).toEqual(['B', 'A']);
		close(up.glyphs[1].y, size - baselineInCell); // A's cell is [0, size]
		// MIDDLE along the column, leftToRight FALSE: columns go left, END puts the last column's left edge at 0.
		const middle = layoutText(
			['AB'],
			style({ horizontal: false, size, justify: ['MIDDLE', 'FIRST'] }),
			boxes,
		);
		close(middle.lines[0].start[1], size); // the column spans [−2, 2]
		const left = layoutText(
			['A', 'A'],
			style({ horizontal: false, leftToRight: false, justify: ['BEGIN', 'END'] }),
			boxes,
		);
		// Columns at 0 and −1 (size 1, spacing 1); the last one's left edge (−1.5) goes to 0.
		close(left.glyphs[1].x, -1 + 1.5 - 0.3);
		// length and maxExtent measure along the column.
		const long = layoutText(['AB'], style({ horizontal: false }), boxes, { maxExtent: 1 });
		close(long.lines[0].length, 1);
		close(long.glyphs[0].scaleY, 0.5 / 1000);
		close(long.glyphs[0].scaleX, 1 / 1000);
	});

	it('empty strings keep their line; an empty list lays out nothing', () => {
		const { glyphs } = layoutText(['A', '', 'A'], style(), boxes);
		expect(glyphs.map((g) => g.y)).toEqual([0, -2]);
		expect(layoutText([], style(), boxes)).toEqual({
			glyphs: [],
			lines: [],
			bounds: null,
			ink: null,
		});
	});
});

describe('text layout in Droid Serif (the bundled SERIF)', () => {
	const font = droidSerif;
	const k = 1 / font.resolution;
	const advance = (text) => {
		let sum = 0;
		const chars = [...text];
		chars.forEach((c, i) => {
			sum += font.glyphs[c].ha + (font.kerning[c + (chars[i + 1] ?? '')] ?? 0);
		});
		return sum * k;
	};

	it('lays a line out by the font’s advance widths and kerning pairs', () => {
		expect(font.kerning.AV).toBeLessThan(0); // the font has kerning, and the layout uses it
		for (const text of ['AVATAR', 'Hello, world', 'X3D Text']) {
			const { glyphs, lines } = layoutText([text], style(), font);
			close(lines[0].length, advance(text), 6);
			const last = glyphs[glyphs.length - 1];
			close(last.x, advance(text) - font.glyphs[text.at(-1)].ha * k, 6);
		}
	});

	it('MIDDLE MIDDLE centres the ink on the origin', () => {
		const { ink, lines } = layoutText(
			['Hxg'],
			style({ justify: ['MIDDLE', 'MIDDLE'], size: 3 }),
			font,
		);
		close(ink.min[0] + ink.max[0], 0, 6);
		close(ink.min[1] + ink.max[1], 0, 6);
		// The ink's left edge is H's x_min from the pen's start; 'g' goes below the baseline.
		close(ink.min[0] - lines[0].start[0], 3 * font.glyphs.H.x_min * k, 6);
		expect(ink.min[1]).toBeLessThan(lines[0].start[1]);
	});
});

/** The points of a typeface outline string (on- and off-curve). */
function outlinePoints(outline) {
	const tokens = outline.split(' ').filter(Boolean);
	const points = [];
	for (let i = 0; i < tokens.length;) {
		const pairs = { m: 1, l: 1, q: 2, b: 3 }[tokens[i++]];
		for (let j = 0; j < pairs; j++, i += 2) points.push([+tokens[i], +tokens[i + 1]]);
	}
	return points;
}

// ---- through the loader ---------------------------------------------------

const scene = (text, fontStyle = '', shape = '<Appearance><Material/></Appearance>') =>
	`<X3D version="4.0"><Scene><Shape>${shape}<Text ${text}>${fontStyle}</Text></Shape></Scene></X3D>`;

async function loadText(x3d, options = {}) {
	const result = await new X3DLoader().setOptions(options).parse(x3d, '', 'text.x3d');
	const meshes = [];
	result.scene.traverse((o) => o instanceof Mesh && meshes.push(o));
	return { result, mesh: meshes[0] ?? null, warnings: result.warnings.map((w) => w.message) };
}

let server;
beforeAll(async () => {
	server = await startServer({ root: fixtures });
});
afterAll(() => server?.close());

describe('Text in the loader', () => {
	it('draws flat text in z = 0 where the layout puts its glyphs, two-sided by default (solid FALSE)', async () => {
		const { mesh, warnings } = await loadText(
			scene(`string='"HH"'`, `<FontStyle justify='"MIDDLE" "MIDDLE"' size="2"/>`),
		);
		expect(warnings).toEqual([]);
		const { geometry, material } = mesh;
		const box = geometry.boundingBox;
		expect(box.min.z).toBe(0);
		expect(box.max.z).toBe(0);
		// 'H': its ink spans x_min..x_max (serif tips) and 0..cap height (flat bottom and top serifs).
		const H = droidSerif.glyphs.H;
		const k = 2 / droidSerif.resolution;
		const capHeight = Math.max(...outlinePoints(H.o).map(([, y]) => y));
		// MIDDLE MIDDLE: the ink box centred on the origin.
		const inkWidth = (H.ha + (droidSerif.kerning.HH ?? 0) + H.x_max - H.x_min) * k;
		close(box.min.x, -inkWidth / 2, 4);
		close(box.max.x, inkWidth / 2, 4);
		close(box.min.y, (-capHeight * k) / 2, 4);
		close(box.max.y, (capHeight * k) / 2, 4);
		expect(geometry.getAttribute('normal').getZ(0)).toBe(1);
		expect(material.type).toBe('MeshPhongMaterial'); // lit by Material, as other meshes
		expect(material.side).toBe(DoubleSide);
		expect(geometry.userData.text).toMatchObject({
			family: 'SERIF',
			style: 'PLAIN',
			fontName: 'Droid Serif',
		});
	});

	it('solid TRUE culls back faces; UnlitMaterial draws unlit', async () => {
		const { mesh } = await loadText(
			scene(
				`string='"A"' solid="true"`,
				'',
				'<Appearance><UnlitMaterial emissiveColor="1 0 0"/></Appearance>',
			),
		);
		expect(mesh.material.side).toBe(FrontSide);
		expect(mesh.material.type).toBe('MeshBasicMaterial');
	});

	it('reads X3DOM’s lower-case elements and one unquoted justify value', async () => {
		const page = `<html><body><x3d><scene><shape><appearance><material></material></appearance>
			<text string='"LineSet"'><fontstyle justify='MIDDLE MIDDLE' size='0.5' family='"SANS"'></fontstyle></text>
			</shape></scene></x3d></body></html>`;
		const { mesh, warnings } = await loadText(page);
		expect(warnings).toEqual([]);
		expect(mesh.geometry.userData.text.family).toBe('SANS');
		const box = mesh.geometry.boundingBox;
		expect(Math.abs(box.min.x + box.max.x)).toBeLessThan(0.05); // centred
	});

	it('picks the first available family; an unknown one falls back to SERIF with a warning', async () => {
		const picked = await loadText(
			scene(`string='"A"'`, `<FontStyle family='"Futura" "TYPEWRITER"' style="BOLD"/>`),
		);
		expect(picked.warnings).toEqual([]);
		expect(picked.mesh.geometry.userData.text).toMatchObject({
			family: 'TYPEWRITER',
			style: 'BOLD',
			fontName: 'Cousine',
		});
		const unknown = await loadText(scene(`string='"A"'`, `<FontStyle family='"Futura"'/>`));
		expect(unknown.warnings).toEqual(['font family "Futura" is not available; SERIF is used']);
		expect(unknown.mesh.geometry.userData.text.family).toBe('SERIF');
	});

	it('draws SANS and TYPEWRITER italics as sheared upright faces, SERIF italics from Droid Serif Italic', async () => {
		const sans = await loadText(
			scene(`string='"I"'`, `<FontStyle family='"SANS"' style="ITALIC"/>`),
		);
		const upright = await loadText(scene(`string='"I"'`, `<FontStyle family='"SANS"'/>`));
		expect(sans.mesh.geometry.userData.text.synthesizedItalic).toBe(true);
		// The stem leans right: its top is shifted by OBLIQUE · height.
		const a = sans.mesh.geometry.boundingBox;
		const b = upright.mesh.geometry.boundingBox;
		close(a.max.x - b.max.x, OBLIQUE * b.max.y, 3);
		const serif = await loadText(scene(`string='"I"'`, `<FontStyle style="BOLDITALIC"/>`));
		expect(serif.mesh.geometry.userData.text).toMatchObject({
			synthesizedItalic: false,
			fontName: 'Droid Serif',
		});
	});

	it('warns about values out of range and unknown enumerants, and draws with the defaults', async () => {
		const { mesh, warnings } = await loadText(
			scene(
				`string='"A"' maxExtent="-1" length="-2"`,
				`<FontStyle size="-1" spacing="-2" style="HEAVY" justify='"CENTER" "TOP" "X"'/>`,
			),
		);
		expect(warnings).toEqual([
			'size -1 is not greater than 0; 1 is used',
			'spacing -2 is negative; 1 is used',
			'style "HEAVY" is not one of PLAIN, BOLD, ITALIC, BOLDITALIC; PLAIN is used',
			'justify has 3 values; the first two are used',
			'justify "CENTER" is not one of BEGIN, FIRST, MIDDLE, END; BEGIN is used',
			'justify "TOP" is not one of BEGIN, FIRST, MIDDLE, END; FIRST is used',
			'maxExtent -1 is negative; no limit is used',
			'negative lengths are read as 0 (the natural length)',
		]);
		expect(mesh).not.toBeNull();
	});

	it('draws missing characters as ? with one warning; empty strings draw nothing and warn nothing', async () => {
		const { mesh, warnings } = await loadText(scene(`string='"A☃B"'`));
		expect(warnings).toEqual(["'☃' (U+2603) not in the font Droid Serif; drawn as '?'"]);
		expect(mesh).not.toBeNull();
		const empty = await loadText(scene(`string='"" ""'`));
		expect(empty.mesh).toBeNull();
		expect(empty.warnings).toEqual([]);
		const none = await loadText(scene(''));
		expect(none.mesh).toBeNull();
		expect(none.result.stats.drawCalls).toBe(0);
	});

	it('uses the app’s fonts: three.js Font objects, typeface data and typeface JSON URLs, by family and style', async () => {
		const font = new Font(boxes);
		const own = await loadText(scene(`string='"AB"'`, `<FontStyle family='"Boxes"'/>`), {
			fonts: { Boxes: font },
		});
		expect(own.warnings).toEqual([]);
		// AB: A's box [0.05, 0.55], B's from 0.5 (kerned): [0.55, 0.85].
		close(own.mesh.geometry.boundingBox.min.x, 0.05, 6);
		close(own.mesh.geometry.boundingBox.max.x, 0.85, 6);
		close(own.mesh.geometry.boundingBox.max.y, 0.7, 6);
		// Replacing a generic family, per style, from a URL.
		const byURL = await loadText(
			scene(`string='"B"'`, `<FontStyle family='"SANS"' style="BOLD"/>`),
			{
				fonts: { SANS: { BOLD: `${server.url}boxes.typeface.json` } },
			},
		);
		expect(byURL.warnings).toEqual([]);
		expect(byURL.mesh.geometry.userData.text.fontName).toBe('Boxes');
		// A URL that does not load: a warning, and the next family of the list.
		const broken = await loadText(scene(`string='"B"'`, `<FontStyle family='"Mine" "SANS"'/>`), {
			fonts: { Mine: `${server.url}missing.json` },
		});
		expect(broken.warnings).toHaveLength(1);
		expect(broken.warnings[0]).toMatch(/the loader's font "Mine" PLAIN could not be used/);
		expect(broken.mesh.geometry.userData.text.fontName).toBe('Arimo');
		expect(() => new X3DLoader().setOptions({ fonts: 'Arial' })).toThrow(/fonts must be an object/);
	});
});
