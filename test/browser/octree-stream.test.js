// Streaming point octrees in a real browser, on clouds the test packs with
// x3d-pack (docs/point-octree.md): the point budget holds in every frame as the renderer
// counts it, nodes arrive coarse to fine, the last node is drawn as a prefix,
// a small memory budget evicts, broken nodes are skipped with a warning and
// nothing stays "loading", dispose frees the GPU and stops fetching, and
// density-following sizes leave no holes on a plane the full cloud covers.
import { mkdtemp, rm, truncate, unlink } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import {
	densityPointSize,
	drawnNode,
	drawnSpacing,
} from '@pointprops/pointprops-material/reference';
import { packPlane } from '../support/octree-clouds.js';

let harness;
let root;
beforeAll(async () => {
	root = await mkdtemp(join(tmpdir(), 'octree-stream-'));
	harness = await openHarness({ entry: new URL('./pages/octree.page.js', import.meta.url), root });
});
afterAll(async () => {
	await harness?.close();
	if (root) await rm(root, { recursive: true, force: true });
});

/** Packs a plane cloud into `folder` of the served root; its URL, and what x3d-pack wrote. */
async function packed(folder, count, cloudOptions, packOptions) {
	const octree = await packPlane(join(root, folder), count, cloudOptions, {
		name: 'plane',
		...packOptions,
	});
	return { base: `${harness.url}${folder}/`, octree };
}

// Above the middle of a 100 × 100 plane, looking down: the view lies inside the plane.
const ABOVE = { position: [0, 0, 80], target: [0, 0, 0] };
const STREAM = { minNodePixels: 0 };
const BUDGET = 100000;

describe('streaming point octrees in the browser', () => {
	it('draws the root first, then nodes coarse to fine, within the budget in every frame and to the point at the end', async () => {
		// x3d-pack's root: one point per cell of cube / 128, about 16,000 of these 200,000.
		const { base, octree } = await packed('budget', 200000, { seed: 3 });
		expect(octree.nodes.get('r').count).toBeLessThan(BUDGET);
		const opened = await harness.call('open', {
			url: `${base}plane.x3d`,
			options: { pointBudget: BUDGET, streaming: STREAM },
			camera: ABOVE,
		});
		expect(opened.warnings).toEqual([]);
		expect(opened.first.drawn.map((d) => d.name)).toEqual(['r']);
		expect(opened.first.rendered).toBe(octree.nodes.get('r').count);
		const { frames, events } = await harness.call('frames');
		for (const f of frames) {
			expect(f.rendered).toBeLessThanOrEqual(BUDGET);
			expect(f.rendered).toBe(f.shown);
		}
		const last = frames.at(-1);
		expect(last.loading).toBe(false);
		expect(last.rendered).toBe(BUDGET);
		// The budget ends inside a node: a prefix of it, the nodes before it whole.
		const prefix = last.drawn.at(-1);
		expect(prefix.count).toBeLessThan(prefix.of);
		for (const d of last.drawn.slice(0, -1)) expect(d.count).toBe(d.of);
		// Coarse to fine: the root came with the load, every other node arrives after its parent.
		const loaded = ['r', ...events.filter((e) => e.type === 'nodeload').map((e) => e.name)];
		expect(loaded.length).toBeGreaterThan(5);
		loaded.forEach((name, i) => {
			if (name !== 'r') expect(loaded.indexOf(name.slice(0, -1))).toBeLessThan(i);
		});
		// A larger budget, with the whole plane in view, draws the whole cloud.
		await harness.call('setBudget', { pointBudget: 1e9 });
		const all = await harness.call('frames', {
			camera: { position: [0, 0, 300], target: [0, 0, 0] },
		});
		expect(all.frames.at(-1).rendered).toBe(200000);
		expect(all.frames.at(-1).total).toBe(200000);
	});

	it('draws a prefix of a single-layout cloud under the budget', async () => {
		const { base } = await packed(
			'single',
			20000,
			{ seed: 4 },
			{ name: 'single', layout: 'single' },
		);
		const opened = await harness.call('open', {
			url: `${base}single.x3d`,
			options: { pointBudget: 1234 },
			camera: ABOVE,
		});
		expect(opened.warnings).toEqual([]);
		expect(opened.first.drawn).toEqual([{ name: 'r', count: 1234, of: 20000 }]);
		expect(opened.first.rendered).toBe(1234);
	});

	it('keeps GPU bytes under a small memory budget by evicting the least recently drawn nodes', async () => {
		const { base, octree } = await packed('evict', 100000, { seed: 5 }, { leafPoints: 2000 });
		// 9 bytes a point: about a third of the cloud, the root (always kept) and two quadrants' nodes.
		const memoryBudget = 300000;
		const pointBudget = 25000;
		expect(octree.nodes.get('r').count).toBeLessThan(pointBudget / 1.2);
		await harness.call('open', {
			url: `${base}plane.x3d`,
			options: { pointBudget, pointMemoryBudget: memoryBudget, streaming: STREAM },
			camera: { position: [-30, -30, 25], target: [-30, -30, 0] },
		});
		const corners = [
			[-30, -30],
			[30, -30],
			[30, 30],
			[-30, 30],
		];
		const frames = [];
		let events = [];
		for (const [x, y] of corners) {
			const out = await harness.call('frames', {
				camera: { position: [x, y, 25], target: [x, y, 0] },
			});
			frames.push(...out.frames);
			events = out.events;
		}
		for (const f of frames) {
			expect(f.gpuBytes).toBeLessThanOrEqual(memoryBudget);
			expect(f.bytes).toBeLessThanOrEqual(memoryBudget);
			expect(f.rendered).toBeLessThanOrEqual(pointBudget);
		}
		expect(events.some((e) => e.type === 'nodeevict')).toBe(true);
		// Each corner was drawn from its own nodes after the earlier ones were evicted.
		expect(frames.at(-1).rendered).toBeGreaterThan(octree.nodes.get('r').count + 1000);
		expect(frames.at(-1).loading).toBe(false);
	});

	it('skips a missing and a corrupt node with warnings; the rest streams and nothing stays loading', async () => {
		const { base, octree } = await packed('broken', 20000, { seed: 6 }, { leafPoints: 1000 });
		const [missing, corrupt] = [...octree.nodes.values()].filter((n) => n.depth === 1);
		await unlink(join(root, 'broken', `n/${missing.name}.pos.bin`));
		await truncate(join(root, 'broken', `n/${corrupt.name}.rgb.bin`), 10);
		await harness.call('open', {
			url: `${base}plane.x3d`,
			options: { pointBudget: 1e9, streaming: STREAM },
			camera: ABOVE,
		});
		const { frames, warnings, events } = await harness.call('frames');
		const last = frames.at(-1);
		expect(last.loading).toBe(false);
		expect(last.nodesFailed).toBe(2);
		expect(
			events
				.filter((e) => e.type === 'nodeerror')
				.map((e) => e.name)
				.sort(),
		).toEqual([missing.name, corrupt.name].sort());
		expect(warnings).toHaveLength(2);
		expect(warnings.find((w) => w.includes(`${missing.name}.pos.bin`))).toMatch(
			new RegExp(`octree node ${missing.name} skipped: .*404`),
		);
		expect(warnings.find((w) => w.includes(`${corrupt.name}.rgb.bin`))).toMatch(
			/has 10 bytes, not \d+/,
		);
		// Everything else is drawn, the broken nodes' descendants included.
		const skipped = missing.count + corrupt.count;
		expect(last.rendered).toBe(20000 - skipped);
	});

	it('frees the GPU buffers and stops fetching when disposed mid-stream', async () => {
		const { base } = await packed('dispose', 40000, { seed: 7 }, { leafPoints: 1000 });
		await harness.call('open', {
			url: `${base}plane.x3d`,
			options: { pointBudget: 1e9, streaming: { ...STREAM, maxUploadsPerFrame: 1 } },
			camera: ABOVE,
		});
		const { frames } = await harness.call('frames', { max: 3, until: 'never' });
		expect(frames.at(-1).loading).toBe(true);
		const out = await harness.call('dispose');
		expect(out.before).toBeGreaterThan(0);
		expect(out.after).toBe(0);
		expect(out.newRequests).toBe(0);
		expect(out.children).toBe(0);
		expect(out.stats).toMatchObject({ gpuBytes: 0, shown: 0, loading: false });
	});
});

describe('density-following sizes', () => {
	it('sizes each splat by the finest drawn level where it lies, as the float64 reference says', async () => {
		// The root cube spans x, y ∈ [−4, 4], z ∈ [−12, −4]; its octant 0 (lower x, y, z) is drawn finer,
		// and in there octant 7 finer still; its octant 4 grows no more than 3 × PointProperties' size.
		const tree = {
			spacing: 0.5,
			children: [
				{ octant: 0, spacing: 0.2, children: [{ octant: 7, spacing: 0.1 }] },
				{ octant: 4, spacing: 0.5, growth: 3 },
			],
		};
		const cubeFromWorld = [1 / 8, 0, 0, 0, 0, 1 / 8, 0, 0, 0, 0, 1 / 8, 0, 0.5, 0.5, 1.5, 1];
		const points = [
			[2, 2, -6], // octant 7 of the root: the root's spacing
			[-3, -3, -11], // octant 0, then its octant 0: 0.2
			[-1, -1, -9], // octant 0, then its octant 7: 0.1
			[1, -2, -10], // octant 4 of the root
		];
		const { widths, projection } = await harness.call('splatWidths', {
			tree,
			cubeFromWorld,
			points,
		});
		points.forEach((p, i) => {
			const cube = [(p[0] + 4) / 8, (p[1] + 4) / 8, (p[2] + 12) / 8];
			const spacing = drawnSpacing(tree, cube);
			const { growth } = drawnNode(tree, cube);
			const expected = densityPointSize({
				spacing,
				growth,
				projection,
				viewportHeight: 64,
				clipW: -p[2],
			});
			expect(spacing).toBe([0.5, 0.2, 0.1, 0.5][i]);
			expect(Math.abs(widths[i] - expected)).toBeLessThanOrEqual(1);
			// The growth limits the last splat: 3 px where the spacing alone gives more.
			if (i === 3) {
				expect(
					densityPointSize({ spacing, projection, viewportHeight: 64, clipW: -p[2] }),
				).toBeGreaterThan(4);
				expect(expected).toBe(3);
			}
		});
	});

	it('leaves no holes on a plane the full cloud covers, where fixed sizes do', async () => {
		// Squares of 3 px over 100,000 points cover every pixel of this view at the full draw.
		const { base } = await packed('holes', 100000, { seed: 8 });
		const pointSize = { pointSizeScaleFactor: 3, pointSizeMinValue: 3, pointSizeMaxValue: 3 };
		const holes = async (pointBudget, densitySize) => {
			await harness.call('setBudget', { pointBudget, densitySize });
			const { frames } = await harness.call('frames');
			const image = new Pixels(await harness.call('image'));
			let black = 0;
			for (let y = 0; y < image.height; y++)
				for (let x = 0; x < image.width; x++)
					if (Math.max(...image.at(x, y).slice(0, 3)) === 0) black++;
			return { black, rendered: frames.at(-1).rendered };
		};
		await harness.call('open', {
			url: `${base}plane.x3d`,
			options: { pointBudget: 1e9, densitySize: true, streaming: STREAM },
			camera: ABOVE,
			material: pointSize,
		});
		const full = await holes(1e9, false);
		expect(full.rendered).toBeGreaterThan(40000);
		expect(full.black).toBe(0);
		const sparse = await holes(3000, false);
		expect(sparse.rendered).toBe(3000);
		expect(sparse.black).toBeGreaterThan(1000);
		const dense = await holes(3000, true);
		expect(dense.rendered).toBe(3000);
		expect(dense.black).toBe(0);
	});
});
