// Scene-wide lookups for the passes that run after a scene is built (ROUTEs,
// cameras, lights): X3D nodes in document order, and every Object3D built for
// a node, including the copies inside clones of USEd ancestors.

/**
 * Every node of the context's scene, in document (pre-)order, each once.
 * @returns {Map<import('../core/node.js').X3DNode, number>} node → index
 */
export function documentOrder(context) {
	return context.memo('x3d:documentOrder', () => {
		const order = new Map();
		const visit = (node) => {
			if (!node || typeof node !== 'object' || order.has(node)) return;
			order.set(node, order.size);
			for (const child of node.childNodes()) visit(child);
		};
		for (const node of context.scene.root.nodes('children')) visit(node);
		return order;
	});
}

/**
 * The Object3Ds built for `node`: its own (the first and the clones of its USEs)
 * and the copies inside clones of USEd nodes that hold it. A USE of a group clones
 * the group's whole subtree; BuildContext records only the clone's root.
 * Inlines of the same URL share clones across contexts and are not followed.
 * @returns {import('three').Object3D[]}
 */
export function objectsOf(context, node) {
	const found = [...context.instancesOf(node)];
	if (found.length === 0) return found;
	const reused = reusedOriginals(context);
	const seen = new Set(found);
	for (let i = 0; i < found.length; i++) {
		const path = [];
		let child = found[i];
		for (let parent = child.parent; parent; child = parent, parent = parent.parent) {
			path.unshift(parent.children.indexOf(child));
			const owner = reused.get(parent);
			if (!owner) continue;
			for (const clone of context.instancesOf(owner).slice(1)) {
				const copy = followPath(clone, path);
				if (copy && !seen.has(copy)) {
					seen.add(copy);
					found.push(copy);
				}
			}
		}
	}
	return found;
}

/** The object in `copy` that sits where `object` sits in `original` (copy is a clone of original). */
export function correspondingObject(original, copy, object) {
	if (original === copy) return object;
	const path = [];
	for (let child = object; child !== original; child = child.parent) {
		if (!child.parent) return null;
		path.unshift(child.parent.children.indexOf(child));
	}
	return followPath(copy, path);
}

function followPath(root, path) {
	let object = root;
	for (const index of path) {
		object = object.children[index];
		if (!object) return null;
	}
	return object;
}

/** First-built objects of nodes that were USEd (and so cloned), to their nodes. */
function reusedOriginals(context) {
	return context.memo('x3d:reusedOriginals', () => {
		const map = new Map();
		for (const [node, objects] of context.instances)
			if (objects.length > 1) map.set(objects[0], node);
		return map;
	});
}

/** The topmost ancestor of an object: the scene's root group while the scene is being built. */
export function rootOf(object) {
	let root = object;
	while (root.parent) root = root.parent;
	return root;
}

/** True for the context of a scene file itself (not of an Inline inside it). */
export const isMainScene = (context) => !(context.inlineChain?.length > 1); // the root scene heads the chain

/**
 * Sorts X3D's bindable results (cameras, backgrounds…) into document order: the
 * main scene's first, by where their nodes are in the file (the first is the one
 * X3D binds), then those of Inlines in the order they were built. Call from the
 * main scene's afterBuild.
 * @template T
 * @param {T[]} list  sorted in place
 * @param {(item: T) => import('../core/node.js').X3DNode | undefined} nodeOf
 */
export function sortBindables(context, list, nodeOf) {
	const order = documentOrder(context);
	const keys = context.shared.x3dBindableOrder ?? (context.shared.x3dBindableOrder = new WeakMap());
	const scene = sceneIndex(context);
	list.forEach((item, index) => {
		const position = order.get(nodeOf(item));
		if (position !== undefined && !keys.has(item)) keys.set(item, scene * 1e9 + position);
		else if (!keys.has(item)) keys.set(item, 1e15 + index);
	});
	list.sort((a, b) => keys.get(a) - keys.get(b));
}

function sceneIndex(context) {
	return context.memo('x3d:sceneIndex', () => {
		const shared = context.shared;
		shared.x3dSceneCount = (shared.x3dSceneCount ?? 0) + 1;
		return shared.x3dSceneCount;
	});
}

/**
 * Moves every child of `source` to `target`, in order, in linear time
 * (`target.add(...source.children)` splices the source's array once per child:
 * quadratic for a scene of 10⁵ top-level nodes).
 */
export function moveChildren(source, target) {
	const children = source.children;
	source.children = [];
	for (const child of children) {
		child.parent = null;
		target.add(child);
	}
	return target;
}

/**
 * The drawn objects of the Shapes whose Appearance holds `node` in `field` (default:
 * the field its type goes in), one [material, object] pair per distinct material
 * (see BuildContext.drawnWith).
 * @returns {[import('three').Material, import('three').Object3D][]}
 */
export function drawnWith(context, node, field = node.nodeType?.containerField) {
	const byMaterial = new Map();
	for (const shape of documentOrder(context).keys()) {
		if (shape.type !== 'Shape' || shape.fields.appearance?.fields?.[field] !== node) continue;
		for (const object of objectsOf(context, shape)) {
			object.traverse((/** @type {import('three').Mesh} */ drawn) => {
				if (drawn.material && !Array.isArray(drawn.material) && !byMaterial.has(drawn.material))
					byMaterial.set(drawn.material, drawn);
			});
		}
	}
	return [...byMaterial];
}
