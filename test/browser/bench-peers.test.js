// The bench's peers block in a real Chromium, on a small cloud: every engine's
// page (this project text and BinaryGeometry, three.js, X3DOM text and
// BinaryGeometry, X_ITE, with and without antialiasing) draws the cloud at the
// compared camera times, its setup is what the report says, and its frames pair
// with this project's (same round, same camera time).
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cameraPath, LIGHT_DIRECTION } from '../../apps/bench/src/scene.js';
import { prepareSurvey, readSurvey, writeRunFiles } from '../../apps/bench/src/survey.js';
import { PEERS } from '../../apps/bench/src/peers/engines.js';
import { runPeers } from '../../apps/bench/src/peers/run.js';
import { pairedRatio } from '../../apps/bench/src/peers/analysis.js';

const POINTS = 3000;
const FRAMES = 2;
let dir;
let result;

beforeAll(async () => {
	dir = await mkdtemp(join(tmpdir(), 'bench-peers-test-'));
	const fixture = new URL('../fixtures/binary/autzen/autzen.x3d', import.meta.url);
	const survey = prepareSurvey(await readSurvey(fixture.pathname), { metresPerUnit: 0.3048 });
	const path = { ...cameraPath(survey.box), lightDirection: LIGHT_DIRECTION };
	const files = await writeRunFiles(dir, survey, {
		grid: { points: [POINTS], scales: [1], textures: [0], lights: [0] },
		baselinePoints: POINTS,
		seed: 1,
		path,
		textureForBaselines: 96,
	});
	result = await runPeers({
		dir,
		cloud: files.clouds.get(POINTS),
		survey,
		path,
		options: {
			width: 96,
			height: 60,
			attenuation: [1, 0, 0.01],
			errorFrames: 2,
			peers: { rounds: 1, frames: FRAMES, scale: 30 },
		},
	});
}, 600_000);

afterAll(async () => {
	if (dir) await rm(dir, { recursive: true, force: true });
});

describe('bench peers', () => {
	it('every engine’s page draws the cloud: pixels differ from the background', () => {
		expect(result.errors.map((e) => e.peer)).toEqual(PEERS.map((p) => p.id));
		for (const error of result.errors) {
			expect(error.drawn, error.peer).toEqual([true, true]);
		}
		for (const peer of PEERS) {
			const load = result.loads.find((l) => l.peer === peer.id);
			expect(load.ms, peer.id).toBeGreaterThan(0);
		}
		expect(result.pageErrors).toEqual([]);
	});

	it('sets every engine up as the report says', () => {
		const { setups } = result;
		expect(setups['ours-text'].materials).toEqual(['PointPropertiesMaterial']);
		expect(setups['ours-binary'].materials).toEqual(['PointPropertiesMaterial']);
		expect(setups.three.materials).toEqual(['PointsMaterial']);
		expect(setups['x3dom-text']).toMatchObject({ antialias: true, gammaCorrection: 'linear' });
		expect(setups['x3dom-text-aa-off'].antialias).toBe(false);
		expect(setups['x_ite-text'].multisampling).toBe(4);
		expect(setups['x_ite-text-aa-off'].multisampling).toBe(0);
		for (const setup of Object.values(setups)) expect(setup.drawingBuffer).toEqual([96, 60]);
	});

	it('draws the same picture where the engines agree, a different one where they should not', () => {
		const error = (id) => result.errors.find((e) => e.peer === id);
		// The same points as text and as BinaryGeometry: the same pixels.
		expect(error('ours-binary').differing).toBeLessThan(0.002);
		// X3DOM gamma-encodes linear-taken colours: every point pixel is brighter.
		expect(error('x3dom-text-aa-off').differing).toBeGreaterThan(0.01);
		// X_ITE without multisampling: the colours agree; only its larger near points differ.
		expect(error('x_ite-text-aa-off').rmse).toBeLessThan(error('x_ite-text').rmse);
	});

	it('times every frame of every engine, and each pairs with its project engine’s frame', () => {
		for (const peer of PEERS) {
			const own = result.samples.filter((s) => s.peer === peer.id);
			expect(own.map((s) => s.time)).toEqual(result.frameTimes[0]);
			for (const sample of own) expect(sample.wallMs).toBeGreaterThan(0);
			if (peer.ours) expect(pairedRatio(result.samples, peer.ours, peer.id).pairs).toBe(FRAMES);
		}
	});
});
