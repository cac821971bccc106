// Reading the point octrees of docs/point-octree.md from the X3D node tree: the
// `x3d-pack` MetadataSet of the cloud, and every octree node's box, counts,
// spacings and buffer URLs, without fetching any point data. Three.js-free.
import { parseBinaryURL } from '../handlers/X3DOM/binary/urls.js';

export const PACK_SET = 'x3d-pack';
export const NODE_SET = 'x3d-pack:node';
const ATTRIBUTES_SET = 'x3d-pack:attributes';
export const LAYOUTS = ['octree', 'single'];
/** 1: a file per extra attribute; 2: one file of a node's extra attributes (docs/point-octree.md). */
export const FORMAT_VERSIONS = [1, 2];

/** The values of a MetadataSet's members by name (typed arrays, string arrays). */
function metadataValues(set) {
	const values = new Map();
	for (const member of set.nodes('value')) {
		if (member?.fields?.name) values.set(member.fields.name, member.fields.value);
	}
	return values;
}

/** The MetadataSet named `name` in a node's metadata field, or null. */
export function metadataSet(node, name) {
	const set = node?.fields?.metadata;
	if (!set || typeof set !== 'object' || set.type !== 'MetadataSet') return null;
	return set.fields.name === name ? set : null;
}

/**
 * The cloud's description, when `node` (a Transform or Group) carries the
 * `x3d-pack` MetadataSet; null otherwise.
 * @returns {PackInfo | null}
 */
export function readPackInfo(node) {
	const set = metadataSet(node, PACK_SET);
	if (!set) return null;
	const v = metadataValues(set);
	const first = (name) => v.get(name)?.[0];
	const cube = v.get('cube');
	return {
		set,
		layout: String(first('layout') ?? ''),
		version: Number(first('version') ?? 0),
		points: Number(first('points') ?? NaN),
		spacing: Number(first('spacing') ?? NaN),
		depth: Number(first('depth') ?? NaN),
		cube: cube?.length === 4 ? { min: [cube[0], cube[1], cube[2]], size: cube[3] } : null,
		attributes: attributeTriples(v.get('attributes') ?? []),
	};
}

function attributeTriples(strings) {
	const list = [];
	for (let i = 0; i + 2 < strings.length; i += 3)
		list.push({ name: strings[i], type: strings[i + 1], components: Number(strings[i + 2]) });
	return list;
}

/**
 * A node's `x3d-pack:node` metadata, checked: spacing, subtree count and the
 * cumulative level lists (increasing counts, one spacing per count). Throws an
 * Error saying what is wrong.
 */
export function readNodeMetadata(node) {
	const set = metadataSet(node, NODE_SET);
	if (!set) return null;
	const v = metadataValues(set);
	const spacing = Number(v.get('spacing')?.[0]);
	const subtreePoints = Number(v.get('subtreePoints')?.[0]);
	const levelSpacing = Array.from(v.get('levelSpacing') ?? [], Number);
	const levelCounts = Array.from(v.get('levelCounts') ?? [], Number);
	if (!(spacing > 0)) throw new Error(`${NODE_SET}: spacing ${v.get('spacing')?.[0]} is not > 0`);
	if (levelCounts.length === 0 || levelCounts.length !== levelSpacing.length)
		throw new Error(
			`${NODE_SET}: levelCounts (${levelCounts.length}) and levelSpacing (${levelSpacing.length}) must be lists of one length`,
		);
	for (let i = 0; i < levelCounts.length; i++) {
		if (!(levelCounts[i] > (levelCounts[i - 1] ?? 0)) || !Number.isInteger(levelCounts[i]))
			throw new Error(`${NODE_SET}: levelCounts ${levelCounts.join(' ')} must increase`);
		if (!(levelSpacing[i] > 0))
			throw new Error(`${NODE_SET}: levelSpacing ${levelSpacing.join(' ')} must be > 0`);
	}
	return {
		spacing,
		subtreePoints: Number.isFinite(subtreePoints) ? subtreePoints : NaN,
		levelSpacing,
		levelCounts,
	};
}

/**
 * The spacing of the first `count` points of a node: that of the finest
 * sub-level the prefix holds whole (docs/point-octree.md, "Level order"), but
 * not finer than the node's own spacing, at which the whole node is drawn:
 * past its grid, a node's sub-levels are not a finer grid over all of it (an
 * inner node's hold the octants it keeps whole, a leaf's its rest). Infinity
 * for a prefix shorter than the first sub-level.
 */
export function prefixSpacing({ spacing, levelSpacing, levelCounts }, count) {
	let finest = Infinity;
	for (let i = 0; i < levelCounts.length && levelCounts[i] <= count; i++) finest = levelSpacing[i];
	return spacing > finest ? spacing : finest;
}

/**
 * One octree node, from the Group (or, with `inline`, the Inline placeholder)
 * that stands for it.
 * @param {import('../../core/node.js').X3DNode} element  the Group, or the Inline
 * @param {{ resolve: (url: string) => string, parent: OctreeNode | null, cube: { min: number[], size: number } }} where
 * @returns {OctreeNode}
 */
export function readOctreeNode(element, { resolve, parent, cube }) {
	const meta = readNodeMetadata(element);
	if (!meta) throw new Error(`no ${NODE_SET} metadata`);
	const isInline = element.type === 'Inline';
	const name = isInline ? stemOf(element.fields.url[0] ?? '') : element.def;
	const octant = parent ? octantOf(name, element, parent) : -1;
	const nodeCube = parent ? childCube(parent.cube, octant) : cube;
	const node = {
		name: name || (parent ? `${parent.name}${octant}` : 'r'),
		depth: parent ? parent.depth + 1 : 0,
		octant,
		parent,
		cube: nodeCube,
		box: boxOf(element, nodeCube),
		...meta,
		count: meta.levelCounts[meta.levelCounts.length - 1],
		element,
		/** The chunk to fetch before the node's own data (Inline placeholders). */
		chunk: isInline ? { urls: Array.from(element.fields.url, resolve) } : null,
		geometry: null,
		children: [],
	};
	if (!isInline) readContents(node, element, resolve);
	return node;
}

/** The node's own points (its Shape's BinaryGeometry) and its child nodes (under LOD or Groups). */
export function readContents(node, group, resolve) {
	const visit = (element, top) => {
		for (const child of element.childNodes()) {
			if (!child || child.type?.startsWith('Metadata')) continue;
			if (child.type === 'Shape') {
				if (top && !node.geometry) node.geometry = readGeometry(child, resolve);
			} else if (readNodeMetadataSafe(child)) {
				node.children.push(readOctreeNode(child, { resolve, parent: node, cube: null }));
			} else visit(child, false);
		}
	};
	visit(group, true);
	node.chunk = null;
}

function readNodeMetadataSafe(element) {
	return (element.type === 'Group' || element.type === 'Inline') && metadataSet(element, NODE_SET);
}

/** The BinaryGeometry of a node's Shape: URLs (resolved), types, quantisation box, extra attributes. */
export function readGeometry(shape, resolve) {
	const geometry = shape.fields.geometry;
	if (!geometry || geometry.type !== 'BinaryGeometry')
		throw new Error(`the node's Shape has no BinaryGeometry`);
	const f = geometry.fields;
	const attributes = {};
	const set = metadataSet(geometry, ATTRIBUTES_SET);
	if (set) {
		for (const member of set.nodes('value')) {
			const [written, type, components] = member.fields.value ?? [];
			const url = parseBinaryURL(written);
			// Version 2: every attribute in one file, `file#offset+stride` (a tight block); version 1:
			// a file per attribute.
			if (url)
				attributes[member.fields.name] = {
					url: resolve(url.file),
					offset: url.offset,
					stride: url.stride,
					written: url.written,
					type,
					components: Number(components) || 1,
				};
		}
	}
	return {
		node: geometry,
		appearance: shape.fields.appearance ?? null,
		vertexCount: f.vertexCount?.[0] ?? 0,
		position: Array.from(f.position),
		size: Array.from(f.size),
		coord: tightBuffer(f.coord, f.coordType, resolve, 'coord'),
		color: tightBuffer(f.color, f.colorType, resolve, 'color'),
		attributes,
	};
}

/** A BinaryGeometry URL of a tight buffer (x3d-pack writes one file per attribute). */
function tightBuffer(value, type, resolve, field) {
	const url = parseBinaryURL(value);
	if (!url) return null;
	if (url.interleaved || url.stride)
		throw new Error(
			`${field} '${url.written}': x3d-pack nodes have one tight buffer per attribute`,
		);
	return { url: resolve(url.file), type };
}

/** Potree's names: the last character of a child's name is its octant, (x << 2) | (y << 1) | z. */
function octantOf(name, element, parent) {
	const digit = Number(name.at(-1));
	if (name.length === parent.name.length + 1 && digit >= 0 && digit <= 7) return digit;
	// Not Potree's names: the side of the parent's cube centre the box centre lies on.
	const c = element.fields.bboxCenter;
	const half = parent.cube.size / 2;
	return [0, 1, 2].reduce(
		(octant, k) => octant | (c[k] >= parent.cube.min[k] + half ? 1 << (2 - k) : 0),
		0,
	);
}

export function childCube(cube, octant) {
	const half = cube.size / 2;
	return {
		min: cube.min.map((v, k) => v + ((octant >> (2 - k)) & 1) * half),
		size: half,
	};
}

/** The declared tight box (bboxCenter/bboxSize), else the node's cube. */
function boxOf(element, cube) {
	const { bboxCenter: c, bboxSize: s } = element.fields;
	if (s && s[0] >= 0 && s[1] >= 0 && s[2] >= 0 && [...c, ...s].every(Number.isFinite))
		return {
			min: [0, 1, 2].map((k) => c[k] - s[k] / 2),
			max: [0, 1, 2].map((k) => c[k] + s[k] / 2),
		};
	return { min: [...cube.min], max: cube.min.map((v) => v + cube.size) };
}

function stemOf(url) {
	const file = url.slice(url.lastIndexOf('/') + 1);
	return file.replace(/\.x3d(\.gz)?$/i, '');
}

/**
 * @typedef {{ set: import('../../core/node.js').X3DNode, layout: string, version: number, points: number, spacing: number, depth: number,
 *   cube: { min: number[], size: number } | null, attributes: { name: string, type: string, components: number }[] }} PackInfo
 * @typedef {object} OctreeNode
 * @property {string} name  Potree's name: r, r4, r47…
 * @property {number} depth
 * @property {number} octant  index in its parent, (x << 2) | (y << 1) | z; −1 for the root
 * @property {OctreeNode | null} parent
 * @property {string} [state]  how far its fetch is (set by StreamingPointCloud)
 * @property {{ min: number[], size: number }} cube
 * @property {{ min: number[], max: number[] }} box  the tight box of the subtree
 * @property {number} spacing
 * @property {number[]} levelSpacing
 * @property {number[]} levelCounts
 * @property {number} count  the node's own points
 * @property {{ urls: string[] } | null} chunk  the hierarchy chunk still to fetch
 * @property {ReturnType<typeof readGeometry> | null} geometry
 * @property {OctreeNode[]} children
 */
