// Density-following point sizes (density-size.js, the material's `densitySize`): the splat size
// follows the spacing of the finest octree level drawn where a point lies, so
// that a smaller point budget draws larger splats and leaves no holes. The
// drawn nodes go to the GPU as a tree in a small integer texture, which the
// vertex shader walks from the root cube down to the point (as Potree's
// adaptive size does). Three-free: encodeDensityTree gives the texels.

/** Texels per row of the tree texture. */
const DENSITY_TREE_WIDTH = 256;
/** The deepest level the shader's walk descends to. */
export const DENSITY_TREE_MAX_DEPTH = 24;

/**
 * The tree as RGBA32UI texels, breadth first (so the children of a node are
 * consecutive, in octant order): R the child mask (bit `octant` set for each
 * child in the tree, octant = (x << 2) | (y << 1) | z), G the index of its first
 * child, B the bits of its spacing (float32, in view units), A the bits of its
 * growth (float32; 0 for none given: no limit).
 * @param {DensityTreeNode} root
 * @returns {{ data: Uint32Array, width: number, height: number, entries: number }}
 */
export function encodeDensityTree(root) {
	const order = [root];
	for (let i = 0; i < order.length; i++) {
		const children = [...(order[i].children ?? [])].sort((a, b) => a.octant - b.octant);
		order.push(...children);
	}
	const width = DENSITY_TREE_WIDTH;
	const height = Math.max(1, Math.ceil(order.length / width));
	const data = new Uint32Array(width * height * 4);
	const floats = new Float32Array(data.buffer);
	let next = 1;
	order.forEach((node, i) => {
		let mask = 0;
		for (const child of node.children ?? []) {
			if (!(child.octant >= 0 && child.octant <= 7) || mask & (1 << child.octant))
				throw new Error(`encodeDensityTree: octant ${child.octant} is not one of 0–7 once each`);
			mask |= 1 << child.octant;
		}
		data[i * 4] = mask;
		data[i * 4 + 1] = mask ? next : 0;
		floats[i * 4 + 2] = node.spacing;
		floats[i * 4 + 3] = node.growth > 0 ? node.growth : 0;
		next += node.children?.length ?? 0;
	});
	return { data, width, height, entries: order.length };
}

/**
 * @typedef {object} DensityTreeNode
 * @property {number} spacing  of the finest level drawn here, world units
 * @property {number} [growth]  the splat here is at most this many times PointProperties' size
 *   (how much sparser the drawn points are than the whole cloud's; none: no limit)
 * @property {number} [octant]  index in the parent, (x << 2) | (y << 1) | z
 * @property {DensityTreeNode[]} [children]
 */
