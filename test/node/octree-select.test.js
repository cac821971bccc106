// Choosing octree nodes under a point budget (select.js), on hand-made nodes:
// projected size orders them, the frustum culls, the budget ends in a prefix,
// missing nodes reserve their points, failed ones pass on to their children.
import { describe, expect, it } from 'vitest';
import { Frustum, Group, Matrix4, PerspectiveCamera } from 'three';
import {
	localView,
	projectedRadius,
	selectNodes,
} from '../../packages/x3d-loader/src/three/octree/select.js';

/** A root over [0, 64]² × [0, 1] with its four quadrants as children (octants 0, 2, 4, 6), `count` points each. */
function quadtree(count) {
	const node = (name, min, size) => ({
		name,
		count,
		box: { min: [min[0], min[1], 0], max: [min[0] + size, min[1] + size, 1] },
		children: [],
	});
	const root = node('r', [0, 0], 64);
	root.children = [
		node('r0', [0, 0], 32),
		node('r2', [0, 32], 32),
		node('r4', [32, 0], 32),
		node('r6', [32, 32], 32),
	];
	return root;
}

function viewFrom(position, target, fov = 60) {
	const camera = new PerspectiveCamera(fov, 1, 0.1, 1e5);
	camera.position.fromArray(position);
	camera.lookAt(...target);
	camera.updateMatrixWorld(true);
	const cloud = new Group();
	cloud.updateMatrixWorld(true);
	return localView(camera, cloud, 500, new Frustum(), new Matrix4());
}

const ready = () => 'ready';

describe('selectNodes', () => {
	it('draws the root, then the children by projected size, the last one as a prefix', () => {
		const root = quadtree(100);
		// Low over the corner of r6, looking across the plane: r6 nearest, r0 farthest.
		const view = viewFrom([75, 66, 20], [32, 32, 0]);
		const sizes = root.children.map((child) => projectedRadius(child, view));
		expect(sizes[3]).toBeGreaterThan(Math.max(sizes[1], sizes[2]));
		expect(Math.min(sizes[1], sizes[2])).toBeGreaterThan(sizes[0]);
		const { drawn, points } = selectNodes(root, view, {
			budget: 350,
			minNodePixels: 0,
			state: ready,
		});
		expect(drawn.map((d) => [d.node.name, d.count])).toEqual([
			['r', 100],
			['r6', 100],
			[sizes[1] > sizes[2] ? 'r2' : 'r4', 100],
			[sizes[1] > sizes[2] ? 'r4' : 'r2', 50],
		]);
		expect(points).toBe(350);
	});

	it('culls nodes outside the frustum and skips those below the minimum size, never the root', () => {
		const root = quadtree(100);
		// Straight down onto r0's middle, narrow: the other quadrants are out of view.
		const view = viewFrom([16, 16, 20], [16, 16, 0], 40);
		expect(
			selectNodes(root, view, { budget: 1e6, minNodePixels: 0, state: ready }).drawn.map(
				(d) => d.node.name,
			),
		).toEqual(['r', 'r0']);
		const far = viewFrom([32, 32, 5000], [32, 32, 0]);
		expect(
			selectNodes(root, far, { budget: 1e6, minNodePixels: 50, state: ready }).drawn.map(
				(d) => d.node.name,
			),
		).toEqual(['r']);
	});

	it('reserves the budget for missing nodes (to fetch, most wanted first) and tries the children of failed ones', () => {
		const root = quadtree(100);
		const view = viewFrom([75, 66, 20], [32, 32, 0]);
		const state = (node) => ({ r6: 'missing', r: 'failed' })[node.name] ?? 'ready';
		const { drawn, wanted, points } = selectNodes(root, view, {
			budget: 250,
			minNodePixels: 0,
			state,
		});
		expect(wanted.map((n) => n.name)).toEqual(['r6']);
		// r failed: no points of its own; r6 reserves 100; two more children share the remaining 150.
		expect(drawn.map((d) => d.count)).toEqual([100, 50]);
		expect(points).toBe(150);
	});
});
