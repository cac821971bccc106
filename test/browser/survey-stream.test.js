// A real survey end to end: the Autzen LiDAR fixture (110,000 points, LAZ)
// packed by x3d-pack into a point octree, streamed by X3DLoader in headless
// Chromium under a small point budget. The first frame needs the root alone,
// the budget holds in every frame as the renderer counts it, and the streamed
// frame draws the survey: most of the pixels the whole cloud covers.
import { copyFile, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { notBackground } from '../harness/pixels.js';
import { pack } from '@pointprops/x3d-pack';
import { writtenNodes } from '../support/octree-clouds.js';

const FIXTURE = fileURLToPath(new URL('../fixtures/las/autzen_trim.laz', import.meta.url));
const BUDGET = 30000;
const SIZE = 320;

let harness;
let root;
let packed;
let camera;
beforeAll(async () => {
	root = await mkdtemp(join(tmpdir(), 'survey-stream-'));
	// A copy of the fixture, packed as a user would pack a survey file.
	const survey = join(root, 'autzen_trim.laz');
	await copyFile(FIXTURE, survey);
	packed = await pack(survey, { output: join(root, 'autzen'), workers: 1 });
	harness = await openHarness({ entry: new URL('./pages/octree.page.js', import.meta.url), root });
	// Straight above the survey's centre (the float64 Transform's translation), all of it in view.
	const center = packed.origin;
	camera = {
		position: [center[0], center[1], center[2] + 1.3 * packed.cube.size],
		target: center,
		far: 10 * packed.cube.size,
	};
});
afterAll(async () => {
	await harness?.close();
	if (root) await rm(root, { recursive: true, force: true });
});

/** Pixels the frame draws (on the black background). */
const lit = async () => new Pixels(await harness.call('image')).count(notBackground([0, 0, 0], 4));

describe('a real survey, packed by x3d-pack and streamed', () => {
	it('needs only the root for the first frame, holds the budget, and draws the survey', async () => {
		expect(packed.points).toBe(110000);
		const nodes = await writtenNodes(join(root, 'autzen'));
		expect(nodes.get('r').count).toBeLessThan(BUDGET);
		const opened = await harness.call('open', {
			url: `${harness.url}autzen/autzen_trim.x3d`,
			options: { pointBudget: BUDGET },
			camera,
			width: SIZE,
			height: SIZE,
		});
		expect(opened.warnings).toEqual([]);
		expect(opened.first.total).toBe(110000);
		expect(opened.first.drawn.map((d) => d.name)).toEqual(['r']);
		expect(opened.first.rendered).toBe(nodes.get('r').count);
		// Before the first frame the load fetched the root scene and the root node's buffers only.
		expect(opened.requests.length).toBeGreaterThan(1);
		for (const url of opened.requests)
			expect(url).toMatch(/\/autzen\/(autzen_trim\.x3d|n\/r\.(pos|rgb)\.bin)$/);

		const { frames } = await harness.call('frames');
		for (const f of frames) {
			expect(f.rendered).toBeLessThanOrEqual(BUDGET);
			expect(f.rendered).toBe(f.shown);
		}
		const last = frames.at(-1);
		expect(last.loading).toBe(false);
		expect(last.nodesFailed).toBe(0);
		expect(last.nodesShown).toBeGreaterThan(1);
		expect(last.rendered).toBeGreaterThan(nodes.get('r').count);
		const streamed = await lit();

		// The whole cloud (no budget, every node) in the same view: the pixels the survey covers.
		await harness.call('setBudget', { pointBudget: 1e9, minNodePixels: 0 });
		await harness.call('frames'); // streams the rest
		const full = await harness.call('frames', { max: 3, until: 'never' });
		expect(full.frames.at(-1).rendered).toBe(110000);
		const all = await lit();
		expect(all).toBeGreaterThan(0.1 * SIZE * SIZE);
		expect(streamed).toBeGreaterThan(0.6 * all);
		// The root alone leaves gaps between its points; density-following sizes close them.
		const rootCount = nodes.get('r').count;
		await harness.call('setBudget', { pointBudget: rootCount, minNodePixels: 50 });
		const rootOnly = await lit();
		await harness.call('setBudget', { densitySize: true });
		const rootDense = await lit();
		expect(rootDense).toBeGreaterThan(rootOnly);
		expect(rootDense).toBeGreaterThan(0.95 * all);
	});
});
