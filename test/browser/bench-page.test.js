// The bench's page in a real Chromium: the scene X3DLoader builds from the bench's
// X3D text draws the same frames as the points, camera rig and material the
// bench builds itself for its baselines (so "same points and camera path"
// holds), and frames come back timed by readPixels and the timer query.
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness } from '@pointprops/test/harness';
import { cameraPath, LIGHT_DIRECTION } from '../../apps/bench/src/scene.js';
import { prepareSurvey, readSurvey, writeRunFiles } from '../../apps/bench/src/survey.js';
import { VARIANTS } from '../../apps/bench/src/baselines.js';

const POINTS = 3000;
const SIZE = { width: 96, height: 60 };
const TIMES = [2.5, 7.5];

let harness;
let dir;
let files;
let survey;
let path;

beforeAll(async () => {
	dir = await mkdtemp(join(tmpdir(), 'bench-page-test-'));
	const fixture = new URL('../fixtures/binary/autzen/autzen.x3d', import.meta.url);
	survey = prepareSurvey(await readSurvey(fixture.pathname), { metresPerUnit: 0.3048 });
	path = { ...cameraPath(survey.box), lightDirection: LIGHT_DIRECTION };
	files = await writeRunFiles(dir, survey, {
		grid: { points: [POINTS], scales: [1], textures: [0, 96], lights: [0, 1] },
		baselinePoints: POINTS,
		seed: 1,
		path,
		textureForBaselines: 96,
	});
	harness = await openHarness({
		entry: new URL('../../apps/bench/src/page/bench.page.js', import.meta.url),
		root: dir,
		viewport: SIZE,
	});
	await harness.call('setup', SIZE);
});

afterAll(async () => {
	await harness?.close();
	if (dir) await rm(dir, { recursive: true, force: true });
});

// loadScene throws when X3DLoader misses a part of the scene (points, texture, camera, animation, light).
const load = (texture) =>
	harness.call('loadScene', {
		url: files.scenes.get(`${POINTS}|${texture}`),
		count: POINTS,
		path,
		texture: files.textures.get(texture) ?? null,
	});

describe('bench page', () => {
	it('X3DLoader builds the bench scene without warnings, and its frames equal the baseline objects’', async () => {
		const loaded = await load(0);
		expect(loaded.warnings).toEqual([]);
		// scale 1: PointProperties min = max = 1, so every point is 1 px as in the baselines.
		const sweep = await harness.call('imageError', {
			scale: 1,
			light: 0,
			times: TIMES,
			referenceKey: 'loaded',
			reference: true,
			keepImage: true,
		});
		expect(sweep.rmse).toBe(0); // against itself
		const lit = Buffer.from(sweep.image.data, 'base64').filter((_, i) => i % 4 !== 3 && _ > 0);
		expect(lit.length).toBeGreaterThan(50); // the camera sees points

		await harness.call('prepareBaselines', {
			...files.clouds.get(POINTS),
			box: survey.box,
			path,
			texture: files.textures.get(96),
			maxLights: 4,
		});
		const round = VARIANTS.find((v) => v.name === '+ round');
		const baseline = await harness.call('variantError', {
			variant: round,
			size: 1,
			times: TIMES,
			referenceKey: 'loaded',
			reference: false,
			keepImage: false,
		});
		expect(baseline).toMatchObject({ rmse: 0, differing: 0 });
		expect(harness.errors).toEqual([]);
	});

	it('stops when the loaded scene lacks what the condition needs', async () => {
		const withoutTexture = harness.call('loadScene', {
			url: files.scenes.get(`${POINTS}|0`),
			count: POINTS,
			path,
			texture: files.textures.get(96),
		});
		await expect(withoutTexture).rejects.toThrow(/did not build the ImageTexture/);
		const wrongCount = harness.call('loadScene', {
			url: files.scenes.get(`${POINTS}|0`),
			count: POINTS + 1,
			path,
			texture: null,
		});
		await expect(wrongCount).rejects.toThrow(/it drew 3000/);
	});

	it('times every frame by readPixels and by the timer query, dropping the warm-up frame', async () => {
		await load(96);
		const { wall, gpu } = await harness.call('measure', { scale: 20, light: 1, times: TIMES });
		expect(wall).toHaveLength(TIMES.length);
		for (const ms of wall) expect(ms).toBeGreaterThan(0);
		expect(gpu).toHaveLength(TIMES.length);
		if (harness.webgl.renderer.includes('SwiftShader')) {
			// docs/design.md §5: SwiftShader has the extension and it agrees with the wall time.
			for (const [i, ms] of gpu.entries()) {
				expect(ms).toBeGreaterThan(0);
				expect(ms).toBeLessThanOrEqual(wall[i] * 1.5);
			}
		}
	});

	it('the light and the texture change the frames they should', async () => {
		await load(96);
		const unlit = await harness.call('imageError', {
			scale: 20,
			light: 0,
			times: TIMES,
			referenceKey: 'textured',
			reference: true,
			keepImage: false,
		});
		expect(unlit.rmse).toBe(0);
		const lit = await harness.call('imageError', {
			scale: 20,
			light: 1,
			times: TIMES,
			referenceKey: 'textured',
			reference: false,
			keepImage: false,
		});
		expect(lit.differing).toBeGreaterThan(0.01);
		await load(0);
		const plain = await harness.call('imageError', {
			scale: 20,
			light: 0,
			times: TIMES,
			referenceKey: 'textured',
			reference: false,
			keepImage: false,
		});
		expect(plain.differing).toBeGreaterThan(0.01);
	});
});
