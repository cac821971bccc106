// The X3D text of a point octree (docs/point-octree.md in the repository):
// the root scene with the first levels, hierarchy chunks as Inlines, and an
// X3DOM page.
import { attributeLayout } from './node-files.js';

export const VERSION = '0.1.0';
export const FORMAT_VERSION = 2;

const ENTITIES = { '&': '&amp;', '<': '&lt;', '>': '&gt;', "'": '&apos;', '"': '&quot;' };
// One pass each (the scene of a large survey has tens of thousands of these values).
const xml = (s) => String(s).replace(/[&<>'"]/g, (c) => ENTITIES[c]);
/** An MFString value: each string quoted, its quotes and backslashes escaped (X3D XML encoding). */
const mfString = (values) =>
	values.map((v) => `"${String(v).replace(/[\\"]/g, (c) => `\\${c}`)}"`).join(' ');
function numbers(values) {
	let s = values.length ? String(values[0]) : '';
	for (let i = 1; i < values.length; i++) s += ' ' + values[i];
	return s;
}

function meta(type, name, value, indent) {
	return metaText(type, name, type === 'MetadataString' ? mfString(value) : numbers(value), indent);
}

/** A metadata node of the value's text (an MFString's quoted, or numbers). */
const metaText = (type, name, text, indent) =>
	`${indent}<${type} containerField='value' name='${xml(name)}' value='${xml(text)}'/>\n`;

/**
 * The spacings' text, cube size / 2^e for each e a scene needs: every sub-level's spacing is one
 * of them (the same few dozen for all nodes), and a double's shortest text is slow to make.
 */
function spacingTexts(size) {
	const made = [];
	return (e) => (made[e] ??= String(size / 2 ** e));
}

const APPEARANCE = `<Appearance DEF='points'><Material emissiveColor='1 1 1'/><PointProperties pointSizeScaleFactor='2' pointSizeMinValue='1' pointSizeMaxValue='2'/></Appearance>`;

/**
 * @typedef {object} TreeNode
 * @property {string} name
 * @property {number} count
 * @property {number[]} levelCounts  cumulative
 * @property {number[]} min  own box (local units)
 * @property {number[]} max
 * @property {number[]} subtreeMin
 * @property {number[]} subtreeMax
 * @property {number} subtreePoints
 * @property {TreeNode[]} children
 * @property {{ pos: string, rgb?: string, nrm?: string }} files
 */

/** The x3d-pack:node metadata of a node. */
function nodeMetadata(node, tree, state, indent) {
	const depth = node.name.length - 1;
	// Sub-level k: one point per cell of the node's size / 2^(k+1) = cube / 2^(depth + k + 1)
	// (wasm/kernels.c, level_order; the same double: the divisions are by powers of 2). A sub-level
	// that adds no point is left out, so that the counts strictly increase.
	let levelSpacing = '';
	let levelCounts = '';
	let last = 0;
	let finest = 0;
	node.levelCounts.forEach((count, k) => {
		if (count === last) return;
		const gap = last === 0 ? '' : ' ';
		finest = depth + k + 1;
		levelSpacing += gap + state.spacing(finest);
		levelCounts += gap + count;
		last = count;
	});
	const spacing =
		tree.layout === 'single' ? state.spacing(finest) : numbers([tree.spacing / 2 ** depth]);
	const i = indent + ' ';
	return (
		`${indent}<MetadataSet containerField='metadata' name='x3d-pack:node'>\n` +
		metaText('MetadataDouble', 'spacing', spacing, i) +
		meta('MetadataDouble', 'subtreePoints', [node.subtreePoints], i) +
		metaText('MetadataDouble', 'levelSpacing', levelSpacing, i) +
		metaText('MetadataInteger', 'levelCounts', levelCounts, i) +
		`${indent}</MetadataSet>\n`
	);
}

const centerOf = (min, max) => min.map((m, k) => (m + max[k]) / 2);
const sizeOf = (min, max) => min.map((m, k) => max[k] - m);
const bbox = (min, max) =>
	`bboxCenter='${numbers(centerOf(min, max))}' bboxSize='${numbers(sizeOf(min, max))}'`;

/** What meta() writes of a string, inside an MFString value. */
const escaped = (value) => xml(mfString([value]).slice(1, -1));

/**
 * Each attribute's MetadataString around its URL, as meta() writes it ('"url" "type"
 * "components"'): made once a scene (sceneFiles), not once a node.
 */
const attributeEntries = (attributes) =>
	attributes.map((a) =>
		meta('MetadataString', a.name, ['\0', a.type, String(a.components)], '').split('\0'),
	);

/** The Shape of a node's own points (the single layout's: DEF'd, with the node's metadata). */
function shape(node, tree, state, indent, single = false) {
	const appearance = state.appearance ? `<Appearance USE='points'/>` : APPEARANCE;
	state.appearance = true;
	const position = centerOf(node.min, node.max);
	const size = sizeOf(node.min, node.max);
	let s = single
		? `${indent}<Shape DEF='${node.name}'>\n${nodeMetadata(node, tree, state, indent + ' ')}${indent} ${appearance}\n`
		: `${indent}<Shape>\n${indent} ${appearance}\n`;
	s += `${indent} <BinaryGeometry primType='"POINTS"' vertexCount='${node.count}' position='${numbers(position)}' size='${numbers(size)}'`;
	const n = `${state.nodes}${node.name}`;
	s += `\n${indent}   coord='${n}.pos.bin' coordType='Int16'`;
	if (node.files.rgb) s += `\n${indent}   color='${n}.rgb.bin' colorType='Uint8'`;
	if (node.files.nrm) s += `\n${indent}   normal='${n}.nrm.bin' normalType='Int8'`;
	if (tree.attributes.length) {
		s += `>\n${indent}  <MetadataSet containerField='metadata' name='x3d-pack:attributes'>\n`;
		const { blocks } = attributeLayout(tree.attributes, node.count);
		const file = escaped(`${n}.att.bin`);
		state.attributes.forEach(([head, tail], i) => {
			const { offset, stride } = blocks[i];
			s += `${indent}   ${head}${file}#${offset}+${stride}${tail}`;
		});
		s += `${indent}  </MetadataSet>\n${indent} </BinaryGeometry>\n`;
	} else s += `/>\n`;
	return s + `${indent}</Shape>\n`;
}

/**
 * A node's Group with its subtree down to depth `stopDepth` (exclusive);
 * children at stopDepth become Inlines of chunks, which `chunks` collects.
 */
function group(node, tree, state, stopDepth, chunks, indent) {
	let s = `${indent}<Group DEF='${node.name}' ${bbox(node.subtreeMin, node.subtreeMax)}>\n`;
	s += nodeMetadata(node, tree, state, indent + ' ');
	if (node.count > 0) s += shape(node, tree, state, indent + ' ');
	if (node.children.length) {
		const center = centerOf(node.subtreeMin, node.subtreeMax);
		const radius = Math.hypot(...sizeOf(node.subtreeMin, node.subtreeMax)) / 2;
		s += `${indent} <LOD center='${numbers(center)}' range='${3 * radius}'>\n${indent}  <Group>\n`;
		for (const child of node.children) {
			if (child.name.length - 1 >= stopDepth) {
				chunks.push(child);
				s += `${indent}   <Inline url='"${state.chunks}${child.name}.x3d"' ${bbox(child.subtreeMin, child.subtreeMax)}>\n`;
				s += nodeMetadata(child, tree, state, indent + '    ');
				s += `${indent}   </Inline>\n`;
			} else s += group(child, tree, state, stopDepth, chunks, indent + '   ');
		}
		s += `${indent}  </Group>\n${indent}  <Group/>\n${indent} </LOD>\n`;
	}
	return s + `${indent}</Group>\n`;
}

const HEAD = `<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 4.0//EN" "https://www.web3d.org/specifications/x3d-4.0.dtd">
`;

/**
 * The root scene and the hierarchy chunks.
 * @param {object} tree  { root: TreeNode, spacing, depth, cube, origin, points, attributes, crs, source, quantizationError, layout, title }
 * @param {number} step  levels per file
 * @param {(name: string, text: string) => void} writeChunk  called for each chunk as it is made
 *   (so that the text of all of them is never in memory at once)
 * @param {Set<string>} [written]  chunks (with all below them) written already: the workers'
 *   (worker.js, bucketChunks)
 * @returns {{ root: string, chunks: number }}  chunks: how many this call wrote
 */
export function sceneFiles(tree, step, writeChunk, written = new Set()) {
	const pending = [];
	const texts = sceneTexts(tree);
	const state = { appearance: false, nodes: 'n/', chunks: 'h/', ...texts };
	const body =
		tree.layout === 'single'
			? shape(tree.root, tree, state, '   ', true)
			: group(tree.root, tree, state, step, pending, '   ');
	const chunks = writeChunks(tree, step, pending, writeChunk, written, texts).length;
	const { origin, root } = tree;
	const center = centerOf(root.subtreeMin, root.subtreeMax);
	const size = sizeOf(root.subtreeMin, root.subtreeMax);
	const world = center.map((c, k) => c + origin[k]);
	const distance = Math.max(size[0], size[1]) * 1.2 + size[2];
	const viewpoint = [world[0], world[1], world[2] + distance];
	let m = `  <MetadataSet containerField='metadata' name='x3d-pack'>\n`;
	const i = '   ';
	m += meta('MetadataString', 'layout', [tree.layout], i);
	m += meta('MetadataInteger', 'version', [FORMAT_VERSION], i);
	m += meta('MetadataDouble', 'points', [tree.points], i);
	m += meta('MetadataDouble', 'spacing', [tree.spacing], i);
	m += meta('MetadataInteger', 'depth', [tree.depth], i);
	m += meta('MetadataDouble', 'cube', [...tree.cube.min, tree.cube.size], i);
	m += meta(
		'MetadataString',
		'attributes',
		tree.attributes.flatMap((a) => [a.name, a.type, String(a.components)]),
		i,
	);
	m += meta('MetadataDouble', 'quantizationError', [tree.quantizationError], i);
	if (tree.crs.wkt) m += meta('MetadataString', 'crs', [tree.crs.wkt], i);
	if (tree.crs.geoKeys) m += meta('MetadataInteger', 'geoKeys', tree.crs.geoKeys, i);
	if (tree.crs.geoDoubleParams)
		m += meta('MetadataDouble', 'geoDoubleParams', tree.crs.geoDoubleParams, i);
	if (tree.crs.geoAsciiParams)
		m += meta('MetadataString', 'geoAsciiParams', [tree.crs.geoAsciiParams], i);
	m += meta('MetadataString', 'source', [tree.source], i);
	m += `  </MetadataSet>\n`;
	const rootText =
		HEAD +
		`<X3D profile='Interchange' version='4.0'>
 <head>
  <meta name='title' content='${xml(tree.title)}'/>
  <meta name='generator' content='x3d-pack ${VERSION}'/>
 </head>
 <Scene>
  <NavigationInfo type='"EXAMINE" "ANY"'/>
  <Viewpoint description='overview' position='${numbers(viewpoint)}' centerOfRotation='${numbers(world)}'/>
  <Transform DEF='cloud' translation='${numbers(origin)}'>
${m}${body}  </Transform>
 </Scene>
</X3D>
`;
	return { root: rootText, chunks };
}

/** What every Shape of a scene shares: its attributes' metadata text, its spacings' text. */
const sceneTexts = (tree) => ({
	attributes: attributeEntries(tree.attributes),
	spacing: spacingTexts(tree.cube.size),
});

/**
 * The hierarchy chunks rooted at `roots` and at the chunk roots below them (every `step` levels),
 * each written by writeChunk as it is made. `tree` needs { cube: { size }, spacing, layout,
 * attributes }. Returns the names of the chunks written.
 * @param {object} tree
 * @param {number} step
 * @param {TreeNode[]} roots
 * @param {(name: string, text: string) => void} writeChunk
 * @returns {string[]}
 */
export function chunkFiles(tree, step, roots, writeChunk) {
	return writeChunks(tree, step, roots, writeChunk, new Set(), sceneTexts(tree));
}

/** chunkFiles, but for the chunks `written` already (and those below them). */
function writeChunks(tree, step, roots, writeChunk, written, texts) {
	const pending = roots.filter((node) => !written.has(node.name));
	const names = [];
	while (pending.length) {
		const node = pending.pop();
		// URLs are relative to the file that holds them: chunks are in h/.
		const local = { appearance: false, nodes: '../n/', chunks: '', ...texts };
		const depth = node.name.length - 1;
		const children = [];
		const text = group(node, tree, local, depth + step, children, '  ');
		pending.push(...children.filter((child) => !written.has(child.name)));
		names.push(node.name);
		writeChunk(
			node.name,
			`${HEAD}<X3D profile='Interchange' version='4.0'>\n <head><meta name='generator' content='x3d-pack ${VERSION}'/></head>\n <Scene>\n${text} </Scene>\n</X3D>\n`,
		);
	}
	return names;
}

/** An X3DOM page that shows the root scene. */
export function htmlPage(title, sceneFile) {
	return `<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>${xml(title)}</title>
<script src="https://www.x3dom.org/download/1.8.3/x3dom-full.js"></script>
<link rel="stylesheet" href="https://www.x3dom.org/download/1.8.3/x3dom.css">
<style>html, body { margin: 0; height: 100%; } x3d { width: 100%; height: 100%; border: 0; display: block; }</style>
</head>
<body>
<x3d>
<scene>
<inline url="${xml(sceneFile)}"></inline>
</scene>
</x3d>
</body>
</html>
`;
}
