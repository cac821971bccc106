// Which octree nodes to draw this frame, as Potree chooses (docs/design.md §7,
// docs/point-octree.md): nodes in the view frustum by projected size, the
// largest first (a priority queue), children only of nodes drawn whole, nodes
// whose bounding sphere projects below a minimum skipped (never the root), and
// the point budget met to the point: the last node drawn is a prefix of its
// level-ordered points. Plain math on three.js's Frustum and Box3; no GPU.
import { Box3, Vector3 } from 'three';

const _box = new Box3();
const _center = new Vector3();

/**
 * The view a selection is made for, in the cloud's local coordinates.
 * @param {import('three').Camera} camera  with up-to-date matrixWorld
 * @param {import('three').Object3D} cloud  with up-to-date matrixWorld
 * @param {number} height  viewport height in CSS pixels
 * @param {import('three').Frustum} frustum  filled in
 * @param {import('three').Matrix4} scratch
 */
export function localView(camera, cloud, height, frustum, scratch) {
	// clip = P · V · W · local: the frustum's planes in the cloud's own coordinates.
	scratch
		.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse)
		.multiply(cloud.matrixWorld);
	frustum.setFromProjectionMatrix(scratch, camera.coordinateSystem);
	const eye = new Vector3().setFromMatrixPosition(camera.matrixWorld);
	eye.applyMatrix4(scratch.copy(cloud.matrixWorld).invert());
	return {
		frustum,
		eye,
		perspective: !(/** @type {any} */ (camera).isOrthographicCamera),
		// A length L at distance d covers L · pixelsPerUnit / d pixels (perspective), L · pixelsPerUnit (orthographic).
		pixelsPerUnit: (camera.projectionMatrix.elements[5] * height) / 2,
		scale: cloud.matrixWorld.getMaxScaleOnAxis(),
	};
}

/** Projected radius in pixels of a node's bounding sphere; Infinity with the eye inside it. */
export function projectedRadius(node, view) {
	const { min, max } = node.box;
	_center.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2);
	const radius = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2;
	if (!view.perspective) return radius * view.scale * view.pixelsPerUnit;
	const distance = _center.distanceTo(view.eye);
	if (distance <= radius) return Infinity;
	return (radius * view.pixelsPerUnit) / distance;
}

function inFrustum(node, view) {
	_box.min.fromArray(node.box.min);
	_box.max.fromArray(node.box.max);
	return view.frustum.intersectsBox(_box);
}

/**
 * @param {import('./format.js').OctreeNode} root
 * @param {ReturnType<typeof localView>} view
 * @param {object} options
 * @param {number} options.budget  points to draw at most
 * @param {number} options.minNodePixels  nodes whose sphere projects smaller are skipped
 * @param {(node) => 'ready' | 'missing' | 'failed'} options.state  ready: drawable now;
 *   missing: not loaded (wanted, and its points reserved in the budget); failed: skipped, its children still tried
 * @returns {{ drawn: { node: object, count: number }[], wanted: object[], points: number }}
 */
export function selectNodes(root, view, { budget, minNodePixels, state }) {
	const heap = new NodeHeap();
	const drawn = [];
	const wanted = [];
	let points = 0;
	let reserved = 0;
	const consider = (node, always) => {
		if (!inFrustum(node, view)) return;
		const priority = projectedRadius(node, view);
		if (always || priority >= minNodePixels) heap.push(node, priority);
	};
	if (root) consider(root, true);
	while (heap.size > 0) {
		const node = heap.pop();
		const remaining = budget - points - reserved;
		if (remaining <= 0) break;
		const status = state(node);
		if (status === 'failed') {
			for (const child of node.children) consider(child, false);
			continue;
		}
		if (status === 'missing') {
			wanted.push(node);
			reserved += Math.min(node.count, remaining);
			continue;
		}
		const count = Math.min(node.count, remaining);
		drawn.push({ node, count });
		points += count;
		if (count < node.count) break; // the prefix: the budget is met
		for (const child of node.children) consider(child, false);
	}
	return { drawn, wanted, points };
}

/** A binary max-heap of nodes by priority. */
class NodeHeap {
	constructor() {
		this.nodes = [];
		this.keys = [];
	}
	get size() {
		return this.nodes.length;
	}
	push(node, key) {
		const { nodes, keys } = this;
		let i = nodes.length;
		nodes.push(node);
		keys.push(key);
		while (i > 0) {
			const parent = (i - 1) >> 1;
			if (keys[parent] >= key) break;
			nodes[i] = nodes[parent];
			keys[i] = keys[parent];
			i = parent;
		}
		nodes[i] = node;
		keys[i] = key;
	}
	pop() {
		const { nodes, keys } = this;
		const top = nodes[0];
		const lastNode = nodes.pop();
		const lastKey = keys.pop();
		const n = nodes.length;
		if (n > 0) {
			let i = 0;
			for (;;) {
				const left = 2 * i + 1;
				if (left >= n) break;
				const right = left + 1;
				const child = right < n && keys[right] > keys[left] ? right : left;
				if (keys[child] <= lastKey) break;
				nodes[i] = nodes[child];
				keys[i] = keys[child];
				i = child;
			}
			nodes[i] = lastNode;
			keys[i] = lastKey;
		}
		return top;
	}
}
