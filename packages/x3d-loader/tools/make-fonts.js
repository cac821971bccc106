// Converts the bundled Text fonts to three.js's typeface format (the data of
// three's `Font`), one module per face in src/three/text/fonts/, each loaded by a
// dynamic import only when a scene's FontStyle asks for that face.
//
//   node packages/x3d-loader/tools/make-fonts.js [--croscore DIR]
//
// Sources (licences in src/three/text/fonts/README.md):
// - SERIF: Droid Serif (Apache-2.0), the same files X_ITE draws SERIF with: the
//   WOFF2 files of the x_ite devDependency (dist/assets/fonts/Droid/).
// - SANS: Arimo, TYPEWRITER: Cousine (OFL-1.1, Chrome OS core fonts), regular and
//   bold (their italics are close to obliques: ITALIC is drawn as a sheared regular
//   or bold, see ../src/three/text/fonts.js): Debian's fonts-croscore
//   (`apt-get download fonts-croscore && dpkg-deb -x fonts-croscore_*.deb /tmp/fonts-src/croscore`),
//   or --croscore DIR.
//
// What changes from the fonts: the outlines (TrueType quadratic contours, font
// units, y up) are written as typeface strings (`m x y`, `l x y`, `q x y cx cy`);
// only the characters of SUBSET are kept; horizontal kerning (GPOS/kern, as
// opentype.js reads it) is kept for pairs of Latin-1 characters as `kerning`
// (an addition to the typeface format; three's own Font ignores it).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import opentype from 'opentype.js';
import { decompress } from 'wawoff2';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '../src/three/text/fonts');
const require = createRequire(join(here, '../../../test/package.json'));
const xite = join(dirname(require.resolve('x_ite')), 'assets/fonts/Droid');
const argCroscore = process.argv.indexOf('--croscore');
const croscore =
	argCroscore > 0
		? process.argv[argCroscore + 1]
		: '/tmp/fonts-src/croscore/usr/share/fonts/truetype/croscore';

/**
 * Characters kept: Latin (Basic, Latin-1, Extended-A), basic Greek and Cyrillic,
 * general punctuation, the euro and a few letterlike, arrow and maths signs.
 */
const SUBSET = [
	[0x20, 0x7e],
	[0xa0, 0x17f],
	[0x384, 0x3ce],
	[0x400, 0x45f],
	[0x2010, 0x2044],
	[0x20ac, 0x20ac],
	[0x2116, 0x2116],
	[0x2122, 0x2122],
	[0x2190, 0x2195],
	[0x2212, 0x2212],
	[0x221e, 0x221e],
	[0x2248, 0x2248],
	[0x2260, 0x2265],
];
/** Characters whose pairs keep their kerning. */
const KERNED = [
	[0x20, 0x7e],
	[0xa0, 0xff],
];

const FACES = {
	'serif-plain': [xite, 'DroidSerif-Regular.woff2'],
	'serif-bold': [xite, 'DroidSerif-Bold.woff2'],
	'serif-italic': [xite, 'DroidSerif-Italic.woff2'],
	'serif-bolditalic': [xite, 'DroidSerif-BoldItalic.woff2'],
	'sans-plain': [croscore, 'Arimo-Regular.ttf'],
	'sans-bold': [croscore, 'Arimo-Bold.ttf'],
	'typewriter-plain': [croscore, 'Cousine-Regular.ttf'],
	'typewriter-bold': [croscore, 'Cousine-Bold.ttf'],
};

// Font units (1/2048 em here): implied on-curve midpoints rounded to a unit are off by at most 1/4096 em.
const round = (v) => Math.round(v);

function outline(path) {
	const parts = [];
	let x = NaN;
	let y = NaN;
	for (const c of path.commands) {
		if (c.type === 'M') parts.push('m', round(c.x), round(c.y));
		else if (c.type === 'L') {
			// opentype.js repeats the end of a curve as a line to it: no segment, left out
			if (round(c.x) !== x || round(c.y) !== y) parts.push('l', round(c.x), round(c.y));
		} else if (c.type === 'Q') parts.push('q', round(c.x), round(c.y), round(c.x1), round(c.y1));
		else if (c.type === 'C')
			parts.push('b', round(c.x), round(c.y), round(c.x1), round(c.y1), round(c.x2), round(c.y2));
		if (c.type !== 'Z') [x, y] = [round(c.x), round(c.y)];
	}
	return parts.join(' ');
}

function* codePoints(ranges) {
	for (const [from, to] of ranges) for (let c = from; c <= to; c++) yield c;
}

async function convert(name, [dir, file]) {
	const path = join(dir, file);
	if (!existsSync(path)) throw new Error(`${path} not found (see the header of this script)`);
	let bytes = readFileSync(path);
	if (file.endsWith('.woff2')) bytes = Buffer.from(await decompress(bytes));
	const font = opentype.parse(
		bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
	);
	if (font.outlinesFormat !== 'truetype') throw new Error(`${file}: not TrueType outlines`);
	const glyphs = {};
	for (const code of codePoints(SUBSET)) {
		const glyph = font.charToGlyph(String.fromCodePoint(code));
		if (!glyph || glyph.index === 0) continue; // not in the font (.notdef)
		const o = outline(glyph.path);
		glyphs[String.fromCodePoint(code)] = {
			ha: glyph.advanceWidth,
			x_min: glyph.xMin ?? 0,
			x_max: glyph.xMax ?? 0,
			o,
		};
	}
	const kerning = {};
	const kerned = [...codePoints(KERNED)]
		.map((c) => String.fromCodePoint(c))
		.filter((c) => glyphs[c]);
	for (const a of kerned) {
		const ga = font.charToGlyph(a);
		for (const b of kerned) {
			const k = font.getKerningValue(ga, font.charToGlyph(b));
			if (k) kerning[a + b] = k;
		}
	}
	const names = font.names.windows ?? font.names;
	const head = font.tables.head;
	const post = font.tables.post;
	const data = {
		familyName: names.fontFamily.en,
		styleName: names.fontSubfamily.en,
		resolution: font.unitsPerEm,
		ascender: font.ascender,
		descender: font.descender,
		lineGap: font.tables.hhea.lineGap,
		boundingBox: { xMin: head.xMin, yMin: head.yMin, xMax: head.xMax, yMax: head.yMax },
		underlinePosition: post.underlinePosition,
		underlineThickness: post.underlineThickness,
		cssFontWeight: font.tables.os2.usWeightClass >= 600 ? 'bold' : 'normal',
		cssFontStyle: /italic/i.test(names.fontSubfamily.en) ? 'italic' : 'normal',
		original_font_information: {
			copyright: names.copyright.en,
			trademark: names.trademark?.en ?? '',
			license: names.license?.en ?? '',
			version: names.version.en,
		},
		glyphs,
		kerning,
	};
	const json = JSON.stringify(data);
	const module =
		`// ${data.familyName} ${data.styleName} (${data.original_font_information.copyright} ${data.original_font_information.license.split('.')[0]}; see README.md here),\n` +
		`// converted from ${file} to three.js's typeface format by tools/make-fonts.js: outlines of\n` +
		`// ${Object.keys(glyphs).length} characters (Latin-1 and Extended-A, basic Greek and Cyrillic, punctuation, a few signs), ${Object.keys(kerning).length} Latin-1 kerning pairs.\n` +
		`export default JSON.parse(${JSON.stringify(json)});\n`;
	writeFileSync(join(out, `${name}.js`), module);
	console.log(
		`${name.padEnd(22)} ${file.padEnd(28)} ${Object.keys(glyphs).length} glyphs, ${Object.keys(kerning).length} kerning pairs, ${(module.length / 1024).toFixed(0)} KiB`,
	);
}

for (const [name, source] of Object.entries(FACES)) await convert(name, source);
