// Streaming point octrees in Node, on clouds x3d-pack writes: the hierarchy read
// from the X3D text, the root node first, selection under the budget with a
// prefix, chunks on demand.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PerspectiveCamera } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { openSite } from '../support/binary-serve.js';
import { packCloud, packPlane, planeCloud } from '../support/octree-clouds.js';
import { prefixSpacing } from '../../packages/x3d-loader/src/three/octree/format.js';

let site;
beforeAll(async () => {
	site = await openSite();
});
afterAll(() => site?.close());

/** The density tree the cloud last gave its material: `watchDensityTree(cloud)()`. */
function watchDensityTree(cloud) {
	let tree;
	const setDensityTree = cloud.material.setDensityTree.bind(cloud.material);
	cloud.material.setDensityTree = (root, matrix) => {
		tree = root;
		return setDensityTree(root, matrix);
	};
	return () => tree;
}

/** A camera `height` above the origin, looking down at it. */
function cameraAbove(height) {
	const camera = new PerspectiveCamera(45, 1, 0.1, 1000);
	camera.position.set(0, 0, height);
	camera.lookAt(0, 0, 0);
	return camera;
}

const settle = async (cloud, camera, frames = 200) => {
	let stats;
	for (let i = 0; i < frames; i++) {
		stats = cloud.update(camera, null);
		if (!stats.loading && i > 2) break;
		await new Promise((r) => setTimeout(r, 5));
	}
	return stats;
};

describe('streaming point octrees', () => {
	it('loads the root first and streams the rest under the budget', async () => {
		// x3d-pack's root holds one point per cell of cube / 128: about 15,000 of these 40,000.
		const octree = await packPlane(
			join(site.root, 'a'),
			40000,
			{ center: [636500, 849100, 400] },
			{ name: 'plane', leafPoints: 1000 },
		);
		expect(octree.nodes.get('r').count).toBeLessThan(20000);
		const result = await new X3DLoader()
			.setOptions({ pointBudget: 20000 })
			.loadAsync(`${site.url}a/plane.x3d`);
		expect(result.warnings.map(String)).toEqual([]);
		expect(result.pointClouds).toHaveLength(1);
		const cloud = result.pointClouds[0];
		expect(cloud.stats.nodesLoaded).toBe(1);
		expect(cloud.stats.total).toBe(40000);
		const camera = new PerspectiveCamera(45, 16 / 9, 1, 10000);
		camera.position.set(636500, 849100, 400 + 150);
		camera.lookAt(636500, 849100, 400);
		const stats = await settle(cloud, camera);
		expect(stats.shown).toBe(20000);
		expect(stats.nodesLoaded).toBeGreaterThan(1);
		cloud.dispose();
	});
});

describe('streaming the extra attributes', () => {
	it("fetches a node's attribute file once and gives each point its own values", async () => {
		const count = 30000;
		const { positions, colors } = planeCloud(count, { center: [1000, 2000, 30] });
		const index = Uint32Array.from({ length: count }, (_, i) => i);
		const code = Uint8Array.from(index, (i) => (i * 7) % 251);
		const time = Float64Array.from(index, (i) => 3e8 + i / 8);
		await packCloud(
			{ positions, colors, attributes: { index, code, time } },
			join(site.root, 'x'),
			{
				name: 'plane',
				leafPoints: 1000,
			},
		);
		const fetched = [];
		const result = await new X3DLoader()
			.setOptions({
				pointBudget: 1e9,
				streaming: { minNodePixels: 0, attributes: ['index', 'code'] },
			})
			.loadAsync(`${site.url}x/plane.x3d`);
		const cloud = result.pointClouds[0];
		const fetch = cloud.fetcher.fetch.bind(cloud.fetcher);
		cloud.fetcher.fetch = (url, ...rest) => (fetched.push(url), fetch(url, ...rest));
		const camera = new PerspectiveCamera(45, 1, 1, 10000);
		camera.position.set(1000, 2000, 200);
		camera.lookAt(1000, 2000, 30);
		expect((await settle(cloud, camera)).shown).toBe(count);
		let seen = 0;
		cloud.traverse((o) => {
			if (!o.isPoints) return;
			const { attributes } = o.geometry;
			expect(Object.keys(attributes).sort()).toEqual(['code', 'color', 'index', 'position']);
			expect(attributes.time).toBeUndefined();
			const n = attributes.position.count;
			expect(attributes.index.array).toHaveLength(n);
			for (let j = 0; j < n; j++) {
				const i = attributes.index.array[j];
				expect(attributes.code.array[j]).toBe(code[i]);
				// The point's colour is its own (planeCloud's, from its place).
				expect(attributes.color.array[j * 3]).toBe(colors[i * 3]);
			}
			seen += n;
		});
		expect(seen).toBe(count);
		// One attribute file a node, fetched once for both attributes.
		const attributeFiles = fetched.filter((url) => url.endsWith('.att.bin'));
		expect(attributeFiles.length).toBeGreaterThan(1);
		expect(new Set(attributeFiles).size).toBe(attributeFiles.length);
		cloud.dispose();
	});
});

describe('density-following sizes: the tree the material gets', () => {
	it('growth 1 everywhere in a full draw; √(whole / drawn) points where a budget thins them', async () => {
		const octree = await packPlane(
			join(site.root, 'g'),
			40000,
			{},
			{ name: 'plane', leafPoints: 1000 },
		);
		const result = await new X3DLoader()
			.setOptions({ pointBudget: 1e9, densitySize: true, streaming: { minNodePixels: 0 } })
			.loadAsync(`${site.url}g/plane.x3d`);
		const cloud = result.pointClouds[0];
		const densityTree = watchDensityTree(cloud);
		const camera = cameraAbove(150);
		const entries = (node, list = []) => {
			list.push(node);
			for (const child of node.children ?? []) entries(child, list);
			return list;
		};
		expect((await settle(cloud, camera)).shown).toBe(40000);
		const full = entries(densityTree());
		expect(full.length).toBe(octree.nodes.size);
		for (const entry of full) expect(entry.growth).toBe(1);

		// The root alone, a quarter of it: its points are 4 × sparser (2 × the spacing) where
		// nothing else is drawn, and the children's regions have their subtrees' points too.
		const root = octree.nodes.get('r');
		const shown = Math.floor(root.count / 4);
		cloud.pointBudget = shown;
		expect(cloud.update(camera, null).shown).toBe(shown);
		expect(densityTree().growth).toBeCloseTo(Math.sqrt(root.count / shown), 12);
		expect(densityTree().growth).toBeCloseTo(2, 3);
		const children = [...octree.nodes.values()].filter((n) => n.depth === 1);
		expect(
			densityTree()
				.children.map((c) => c.octant)
				.sort(),
		).toEqual(children.map((c) => Number(c.name.at(-1))).sort());
		const below = 40000 - root.count;
		for (const entry of densityTree().children) {
			const child = children.find((c) => Number(c.name.at(-1)) === entry.octant);
			const subtree = [...octree.nodes.values()]
				.filter((n) => n.name.startsWith(child.name))
				.reduce((sum, n) => sum + n.count, 0);
			const share = subtree / below;
			const whole = root.count * share + subtree;
			const drawn = shown * share;
			expect(entry.growth).toBeCloseTo(Math.sqrt(whole / drawn), 9);
			expect(entry.children ?? []).toEqual([]);
		}
		cloud.dispose();
	});
});

describe('the spacing of a prefix', () => {
	it('is its finest whole sub-level, but not finer than the node: past its grid a node is not evenly finer', async () => {
		const node = { spacing: 1, levelSpacing: [8, 4, 2, 1, 0.5], levelCounts: [1, 4, 16, 64, 100] };
		expect([0, 3, 10, 63, 64, 99, 100].map((count) => prefixSpacing(node, count))).toEqual([
			Infinity,
			8,
			4,
			2,
			1,
			1,
			1,
		]);
		expect(prefixSpacing({ ...node, spacing: NaN }, 100)).toBe(0.5);
		// 3,000 points on a plane: the root's grid (128² cells) takes most of them and keeps the few
		// left whole (each octant's fewer than minChildPoints, 125): sub-levels past its grid, a
		// prefix into them, which the density tree sizes at the root's spacing.
		const octree = await packPlane(
			join(site.root, 'p'),
			3000,
			{},
			{ name: 'plane', leafPoints: 1000 },
		);
		expect([...octree.nodes.keys()]).toEqual(['r']);
		const result = await new X3DLoader()
			.setOptions({ pointBudget: 2999, densitySize: true, streaming: { minNodePixels: 0 } })
			.loadAsync(`${site.url}p/plane.x3d`);
		const cloud = result.pointClouds[0];
		const densityTree = watchDensityTree(cloud);
		const camera = cameraAbove(150);
		expect((await settle(cloud, camera)).shown).toBe(2999);
		const root = cloud.root;
		expect(root.levelSpacing.length).toBeGreaterThan(7);
		expect(root.levelCounts[6]).toBeLessThan(2999);
		expect(densityTree().spacing).toBeCloseTo(
			root.spacing * cloud.matrixWorld.getMaxScaleOnAxis(),
			12,
		);
		cloud.dispose();
	});
});

describe('point octrees, static and chunked', () => {
	it("builds the plain X3D scene graph with pointOctrees: 'static'", async () => {
		// 30,000 points: nodes down to depth 2, so that chunks of 2 levels hold chunks.
		const octree = await packPlane(
			join(site.root, 'b'),
			30000,
			{},
			{ name: 'plane', leafPoints: 1000, hierarchyStep: 2 },
		);
		expect(octree.chunks).toBeGreaterThan(0);
		const result = await new X3DLoader()
			.setOptions({ pointOctrees: 'static' })
			.loadAsync(`${site.url}b/plane.x3d`);
		expect(result.pointClouds).toEqual([]);
		expect(result.stats.points).toBe(30000);
	});

	it('fetches hierarchy chunks on demand and resolves their URLs against the chunk', async () => {
		const octree = await packPlane(
			join(site.root, 'c'),
			30000,
			{},
			{ name: 'plane', leafPoints: 1000, hierarchyStep: 2 },
		);
		expect(octree.chunks).toBeGreaterThan(0);
		const result = await new X3DLoader()
			.setOptions({ pointBudget: 1e6, streaming: { minNodePixels: 0 } })
			.loadAsync(`${site.url}c/plane.x3d`);
		const cloud = result.pointClouds[0];
		const camera = cameraAbove(120);
		const stats = await settle(cloud, camera);
		expect(result.warnings.map(String)).toEqual([]);
		expect(stats.shown).toBe(30000);
		expect(stats.nodesLoaded).toBe(octree.nodes.size);
		cloud.dispose();
		expect(cloud.stats.nodesLoaded).toBe(0);
	});
});

describe('cancelling', () => {
	it('abort() stops a load under way (it rejects with an AbortError); the loader stays usable', async () => {
		const octree = await packPlane(join(site.root, 'd'), 6000, {}, { name: 'plane' });
		const loader = new X3DLoader();
		const clouds = [];
		loader.setOptions({ onWarning: () => {} });
		const text = octree.text;
		const loading = loader
			.parse(text, `${site.url}d/`, `${site.url}d/plane.x3d`)
			.then((result) => clouds.push(...result.pointClouds));
		loader.abort();
		await expect(loading).rejects.toMatchObject({ name: 'AbortError' });
		expect(clouds).toEqual([]);
		// A later load with the same loader is not affected.
		const result = await loader.parse(text, `${site.url}d/`, `${site.url}d/plane.x3d`);
		expect(result.pointClouds[0].stats.nodesLoaded).toBe(1);
		result.pointClouds[0].dispose();
	});
});
