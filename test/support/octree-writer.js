// A small writer of point octrees as docs/point-octree.md describes them (the
// format x3d-pack writes), for the streaming tests until x3d-pack's function
// API is on main. It follows the document, not the loader's code: Potree node
// names, additive nodes that take one point per cell of their spacing, level
// order inside a node, Int16 positions over each node's own box, Uint8 sRGB
// colours, hierarchy chunks as Inlines every `hierarchyStep` levels.

const PRECISION = 32767;

/**
 * @param {object} cloud
 * @param {Float64Array | number[]} cloud.positions  x y z per point (any offset)
 * @param {Uint8Array | number[]} [cloud.colors]  sRGB bytes, 3 per point
 * @param {object} [options]
 * @param {string} [options.name]  the root scene's file stem
 * @param {'octree' | 'single'} [options.layout]
 * @param {number} [options.maxDepth]  deepest level; its nodes take every point left
 * @param {number} [options.leafPoints]  a node with no more points than this takes them all (a leaf)
 * @param {number} [options.cells]  cells per axis of a node's grid (root spacing = cube / cells)
 * @param {number} [options.subLevels]  sub-levels inside a node (coarsest = spacing · 2^(n−1))
 * @param {number} [options.hierarchyStep]  levels per hierarchy file
 * @param {string} [options.appearance]  the Appearance's inner X3D
 * @returns {{ files: Record<string, Uint8Array | string>, root: string, nodes: Map<string, WrittenNode> }}
 */
export function writeOctree(cloud, options = {}) {
	const {
		name = 'cloud',
		layout = 'octree',
		maxDepth = 6,
		leafPoints = 2000,
		cells = 32,
		subLevels = 3,
		hierarchyStep = 4,
		appearance = "<PointProperties pointSizeScaleFactor='1' pointSizeMinValue='1' pointSizeMaxValue='1'/>",
	} = options;
	const positions = Float64Array.from(cloud.positions);
	const count = positions.length / 3;
	const colors = cloud.colors ? Uint8Array.from(cloud.colors) : null;
	const min = [0, 1, 2].map((k) => minOf(positions, k));
	const max = [0, 1, 2].map((k) => maxOf(positions, k));
	const offset = min.map(Math.floor);
	const local = Float64Array.from(positions, (v, i) => v - offset[i % 3]);
	const cubeMin = min.map((v, k) => v - offset[k]);
	const cubeSize = Math.max(...max.map((v, k) => v - min[k])) * 1.0001 || 1;
	const rootSpacing = cubeSize / cells;
	const files = {};
	const nodes = new Map();

	const writeNode = (nodeName, depth, cube, indices) => {
		const spacing = rootSpacing / 2 ** depth;
		const leaf = depth >= maxDepth || layout === 'single' || indices.length <= leafPoints;
		const own = leaf ? indices : gridSample(local, indices, cube.min, spacing);
		const taken = new Set(own);
		const rest = leaf ? [] : indices.filter((i) => !taken.has(i));
		const levels = levelOrder(local, own, cube.min, spacing, subLevels, leaf);
		const node = {
			name: nodeName,
			depth,
			cube,
			spacing: levels.spacing[levels.spacing.length - 1],
			order: levels.order,
			levelSpacing: levels.spacing,
			levelCounts: levels.counts,
			box: boxOf(local, indices),
			ownBox: boxOf(local, levels.order),
			children: [],
			subtreePoints: indices.length,
		};
		nodes.set(nodeName, node);
		writeBuffers(files, node, local, colors);
		const byOctant = Array.from({ length: 8 }, () => []);
		const half = cube.size / 2;
		for (const i of rest) {
			const octant =
				(local[i * 3] >= cube.min[0] + half ? 4 : 0) |
				(local[i * 3 + 1] >= cube.min[1] + half ? 2 : 0) |
				(local[i * 3 + 2] >= cube.min[2] + half ? 1 : 0);
			byOctant[octant].push(i);
		}
		byOctant.forEach((members, octant) => {
			if (members.length === 0) return;
			const childCube = {
				min: cube.min.map((v, k) => v + ((octant >> (2 - k)) & 1) * half),
				size: half,
			};
			node.children.push(writeNode(nodeName + octant, depth + 1, childCube, members));
		});
		return node;
	};
	const all = Array.from({ length: count }, (_, i) => i);
	const root = writeNode('r', 0, { min: cubeMin, size: cubeSize }, all);

	const appearanceOf = (state) => {
		if (state.defined) return "<Appearance USE='points'/>";
		state.defined = true;
		return `<Appearance DEF='points'>${appearance}</Appearance>`;
	};
	// URLs are relative to the file that holds them (X3D's rule): chunks in h/ reach n/ by ../.
	const groupXML = (node, state, prefix = '') => {
		const ownAppearance = appearanceOf(state);
		const lod = node.children.length
			? `<LOD center='${numbers(centerOf(node.box))}' range='${3 * radiusOf(node.box)}'><Group>${node.children
					.map((child) =>
						child.depth % hierarchyStep === 0 ? inlineXML(child) : groupXML(child, state, prefix),
					)
					.join('')}</Group><Group/></LOD>`
			: '';
		return `<Group DEF='${node.name}' bboxCenter='${numbers(centerOf(node.box))}' bboxSize='${numbers(sizeOf(node.box))}'>${nodeMetadata(node)}<Shape>${ownAppearance}${geometryXML(node, colors, prefix)}</Shape>${lod}</Group>`;
	};
	const inlineXML = (node) => {
		const chunkState = { defined: false };
		files[`h/${node.name}.x3d`] = x3d(groupXML(node, chunkState, '../'));
		return `<Inline url='"h/${node.name}.x3d"' bboxCenter='${numbers(centerOf(node.box))}' bboxSize='${numbers(sizeOf(node.box))}'>${nodeMetadata(node)}</Inline>`;
	};
	const packMetadata = `<MetadataSet containerField='metadata' name='x3d-pack'>
<MetadataString name='layout' value='"${layout}"'/>
<MetadataInteger name='version' value='1'/>
<MetadataDouble name='points' value='${count}'/>
<MetadataDouble name='spacing' value='${rootSpacing}'/>
<MetadataInteger name='depth' value='${Math.max(...[...nodes.values()].map((n) => n.depth))}'/>
<MetadataDouble name='cube' value='${numbers([...cubeMin, cubeSize])}'/>
<MetadataString name='attributes' value=''/>
</MetadataSet>`;
	const body =
		layout === 'single'
			? `<Shape>${nodeMetadata(root)}<Appearance DEF='points'>${appearance}</Appearance>${geometryXML(root, colors)}</Shape>`
			: groupXML(root, { defined: false });
	const rootFile = `${name}.x3d`;
	files[rootFile] = x3d(
		`<Viewpoint description='overview' position='${numbers(centerOf(root.box).map((v, k) => v + offset[k] + (k === 2 ? cubeSize * 2 : 0)))}'/><Transform DEF='cloud' translation='${numbers(offset)}'>${packMetadata}${body}</Transform>`,
	);
	return { files, root: rootFile, nodes, offset };
}

/** One point per occupied cell of `spacing` (the first met), in input order. */
function gridSample(p, indices, origin, spacing) {
	const seen = new Set();
	const chosen = [];
	for (const i of indices) {
		const key = cellKey(p, i, origin, spacing);
		if (!seen.has(key)) {
			seen.add(key);
			chosen.push(i);
		}
	}
	return chosen;
}

/**
 * The node's points sorted by sub-level: one per occupied cell of spacing·2^(n−1),
 * then of each finer grid, down to the node's spacing (a leaf goes on halving until
 * every point is placed).
 */
function levelOrder(p, own, origin, spacing, subLevels, leaf) {
	const order = [];
	const spacings = [];
	const counts = [];
	let left = own;
	for (let level = 0; left.length > 0; level++) {
		const cell = spacing * 2 ** (subLevels - 1 - level);
		const occupied = new Set(order.map((i) => cellKey(p, i, origin, cell)));
		const next = [];
		const finest = level >= subLevels - 1 && (!leaf || level >= subLevels + 12);
		for (const i of left) {
			const key = cellKey(p, i, origin, cell);
			if (finest || !occupied.has(key)) {
				occupied.add(key);
				order.push(i);
			} else next.push(i);
		}
		left = next;
		if (order.length > (counts[counts.length - 1] ?? 0)) {
			spacings.push(cell);
			counts.push(order.length);
		}
	}
	return { order, spacing: spacings, counts };
}

function cellKey(p, i, origin, cell) {
	const x = Math.floor((p[i * 3] - origin[0]) / cell);
	const y = Math.floor((p[i * 3 + 1] - origin[1]) / cell);
	const z = Math.floor((p[i * 3 + 2] - origin[2]) / cell);
	return (x * 1048576 + y) * 1048576 + z;
}

function writeBuffers(files, node, p, colors) {
	const { order, ownBox } = node;
	const center = centerOf(ownBox);
	const size = sizeOf(ownBox);
	const codes = new Int16Array(order.length * 3);
	order.forEach((i, j) => {
		for (let k = 0; k < 3; k++)
			codes[j * 3 + k] =
				size[k] > 0 ? Math.round(((p[i * 3 + k] - center[k]) / size[k]) * PRECISION) : 0;
	});
	files[`n/${node.name}.pos.bin`] = new Uint8Array(codes.buffer);
	if (colors) {
		const rgb = new Uint8Array(order.length * 3);
		order.forEach((i, j) => rgb.set(colors.subarray(i * 3, i * 3 + 3), j * 3));
		files[`n/${node.name}.rgb.bin`] = rgb;
	}
}

function geometryXML(node, colors, prefix = '') {
	const box = node.ownBox;
	return `<BinaryGeometry primType='"POINTS"' vertexCount='${node.order.length}' position='${numbers(centerOf(box))}' size='${numbers(sizeOf(box))}' coord='"${prefix}n/${node.name}.pos.bin"' coordType='Int16'${
		colors ? ` color='"${prefix}n/${node.name}.rgb.bin"' colorType='Uint8'` : ''
	}/>`;
}

function nodeMetadata(node) {
	return `<MetadataSet containerField='metadata' name='x3d-pack:node'><MetadataDouble name='spacing' value='${node.spacing}'/><MetadataDouble name='subtreePoints' value='${node.subtreePoints}'/><MetadataDouble name='levelSpacing' value='${numbers(node.levelSpacing)}'/><MetadataInteger name='levelCounts' value='${node.levelCounts.join(' ')}'/></MetadataSet>`;
}

const x3d = (scene) =>
	`<?xml version="1.0" encoding="UTF-8"?>\n<X3D profile='Interchange' version='4.0'><head><meta name='generator' content='test octree-writer'/></head><Scene>${scene}</Scene></X3D>\n`;

function boxOf(p, indices) {
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (const i of indices)
		for (let k = 0; k < 3; k++) {
			min[k] = Math.min(min[k], p[i * 3 + k]);
			max[k] = Math.max(max[k], p[i * 3 + k]);
		}
	return { min, max };
}
const centerOf = (box) => box.min.map((v, k) => (v + box.max[k]) / 2);
const sizeOf = (box) => box.min.map((v, k) => box.max[k] - v);
const radiusOf = (box) => Math.hypot(...sizeOf(box)) / 2;
const numbers = (values) => Array.from(values, (v) => String(v)).join(' ');
function minOf(p, k) {
	let m = Infinity;
	for (let i = k; i < p.length; i += 3) if (p[i] < m) m = p[i];
	return m;
}
function maxOf(p, k) {
	let m = -Infinity;
	for (let i = k; i < p.length; i += 3) if (p[i] > m) m = p[i];
	return m;
}

/**
 * @typedef {{ name: string, depth: number, spacing: number, order: number[], levelSpacing: number[],
 *   levelCounts: number[], box: { min: number[], max: number[] }, children: WrittenNode[] }} WrittenNode
 */
