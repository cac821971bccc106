// The conformance scenes (third-party X3D, see test/fixtures/conformance/README.md)
// and what loading them may warn about.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export const conformanceRoot = fileURLToPath(new URL('../fixtures/conformance/', import.meta.url));

/** Scene files of the corpus (MANIFEST.tsv rows that are .x3d, .html or .xhtml). */
export const conformanceScenes = readFileSync(`${conformanceRoot}MANIFEST.tsv`, 'utf8')
	.trim()
	.split('\n')
	.slice(1)
	.map((row) => row.split('\t')[0])
	.filter((path) => /\.(x3d|x?html)$/.test(path));

/**
 * Scenes that draw nothing in this project, and why: everything they would
 * draw is outside the importer's node set or in files the corpus lacks.
 */
export const drawsNothing = {
	'x3dom__x3dom/test/regression-suite/test/cases/geoTypes/binGeo.x3d':
		'its .bin files are missing from the corpus',
	'x3dom__x3dom/test/regression-suite/test/cases/geoTypes/binGeoi.x3d':
		'its .bin files are missing from the corpus',
	'x3dom__x3dom/test/regression-suite/test/cases/points/PT_sacp.x3d':
		'its .bin files are missing from the corpus',
	'x3dom__x3dom/test/regression-suite/test/cases/points/ArchimedesPointPropertiesBinaryGeo.html':
		'inlines PT_sacp.x3d (missing .bin files)',
	'x3dom__x3dom/test/regression-suite/test/cases/inlineEvents/inlineEvents.html':
		'its Inline gets its url from a script',
};

/** Nodes outside the importer's node set: warnings about them are expected. */
const OUTSIDE = [
	'Script',
	'TouchSensor',
	'Texture',
	'CommonSurfaceShader',
	'Plane',
	'MatrixTransform',
	'MultiTexture',
];

/** X3DOM-only attributes seen in the corpus (glTF-converted pages, X3DOM's own fields). */
const X3DOM_ATTRIBUTES = [
	'normalspace',
	'normalbias',
	'unlit',
	'flipy',
	'channel',
	'cycletime',
	'elapsedtime',
	'fraction_changed',
	'isactive',
	'ispaused',
	'time',
	'shading',
	'first',
	'firstcycle',
	'_buffer',
	'duration',
	'set_fraction',
];

/** Whether a warning is one the corpus is expected to cause, and which kind. */
export function expectedWarningKind(warning) {
	const m = warning.message;
	const node = (warning.node ?? '').split(' ')[0].toLowerCase();
	if (
		OUTSIDE.some((name) => name.toLowerCase() === node) ||
		new RegExp(`unknown node (${OUTSIDE.join('|')})\\b`, 'i').test(m)
	)
		return 'outside the node set';
	if (/is not executed/.test(m)) return 'not executed';
	if (
		/could not load|texture not loaded|images cannot be decoded|no URL given|Inline without url/.test(
			m,
		)
	)
		return 'missing file';
	if (
		/^unknown field "([^"]+)"/.test(m) &&
		X3DOM_ATTRIBUTES.includes(/^unknown field "([^"]+)"/.exec(m)[1].toLowerCase())
	)
		return 'X3DOM-only field';
	if (/no node field "baseColorTexture"/.test(m)) return 'X3DOM-only field';
	if (/^HTML markup repaired/.test(m)) return 'HTML repair';
	// X3DOM's interpolation="CUBICSPLINE": read, its tangents not used.
	if (/^CUBICSPLINE: the tangents are not used/.test(m)) return 'X3DOM-only CUBICSPLINE tangents';
	if (/^\w+Texture is not applied$/.test(m))
		return 'X3D 4 material textures are outside the node set';
	if (/^UNIT .* is not applied/.test(m)) return 'UNIT outside the node set';
	if (/global FALSE scopes this light/.test(m)) return 'scoped light (three.js lights are global)';
	if (/^ROUTE /.test(m) && new RegExp(OUTSIDE.join('|')).test(m))
		return 'route from or to a node outside the set';
	if (/Billboard is built as a plain group/.test(m)) return 'Billboard as a group';
	// newlines_in_string.x3d tests a newline inside a Text string (invalid X3D: one string per line).
	if (/a newline inside a string does not start a line/.test(m))
		return 'newline inside a Text string';
	return null;
}
