// The octree's nodes as a tree (the X3D files need each node's subtree: its box,
// its points, its children), from the summaries the workers return.

/**
 * Node summaries → a tree with subtree boxes and counts, rooted at node `rootName` (the whole
 * octree's, 'r', or a bucket's subtree: worker.js). Every other node's parent must be there.
 */
export function assembleTree(nodes, rootName = 'r') {
	const byName = new Map();
	for (const n of nodes)
		byName.set(n.name, {
			...n,
			children: [],
			subtreeMin: [...n.min],
			subtreeMax: [...n.max],
			subtreePoints: n.count,
		});
	const names = [...byName.keys()].sort((a, b) => b.length - a.length || (a < b ? -1 : 1));
	let depth = 0;
	for (const name of names) {
		const node = byName.get(name);
		depth = Math.max(depth, name.length - 1);
		if (name === rootName) continue;
		const parentName = name.slice(0, -1);
		const parent = byName.get(parentName);
		if (!parent) {
			throw new Error(`x3d-pack: internal error: node ${name} has no parent ${parentName}`);
		}
		parent.children.push(node);
		parent.subtreePoints += node.subtreePoints;
		for (let k = 0; k < 3; k++) {
			parent.subtreeMin[k] = Math.min(parent.subtreeMin[k], node.subtreeMin[k]);
			parent.subtreeMax[k] = Math.max(parent.subtreeMax[k], node.subtreeMax[k]);
		}
	}
	for (const node of byName.values()) node.children.sort((a, b) => (a.name < b.name ? -1 : 1));
	const root = byName.get(rootName);
	if (!root) throw new Error(`x3d-pack: internal error: no node ${rootName}`);
	return { root, depth };
}
