// The peers block's plan and numbers, in Node: options, the round order, the
// camera translation, the text scene's values, and that ratios come from paired
// frames (same round, same camera time) and image errors from the same times.
import { describe, expect, it } from 'vitest';
import { allNodeTypes, NodeRegistry, parseX3D } from '@pointprops/x3d-loader/core';
import { parseOptions } from '../../apps/bench/src/sweep.js';
import { cameraPath, translationAt } from '../../apps/bench/src/scene.js';
import { dequantize } from '../../apps/bench/src/cloud.js';
import { PEERS, roundOrder } from '../../apps/bench/src/peers/engines.js';
import {
	pairedLoadRatio,
	pairedRatio,
	peerSummaries,
} from '../../apps/bench/src/peers/analysis.js';
import { imageErrors } from '../../apps/bench/src/peers/run.js';
import { colorText, peerScene, pointText } from '../../apps/bench/src/peers/scene.js';

describe('peers options', () => {
	it('has a short block in the default run, the whole block alone with --peers', () => {
		const defaults = parseOptions([]);
		expect(defaults.peers).toEqual({ points: 100000, scale: 30, rounds: 2, frames: 3 });
		expect(defaults.sweep && defaults.baselines).toBe(true);
		const only = parseOptions(['--', '--peers', '--rounds', '4', '--peers-points', '5000']);
		expect(only.peers).toEqual({ points: 5000, scale: 30, rounds: 4, frames: 5 });
		expect(only.sweep || only.baselines).toBe(false);
		expect(parseOptions(['--no-peers']).peers).toBeNull();
		expect(parseOptions(['--full']).peers.points).toBe(1146222);
		expect(() => parseOptions(['--peers-points', '0'])).toThrow(/--peers-points/);
		expect(() => parseOptions(['--peers-scale', '0.5'])).toThrow(/--peers-scale/);
	});

	it('rotates the engines round by round, each first once', () => {
		const firsts = PEERS.map((_, round) => roundOrder(PEERS, round)[0].id);
		expect(new Set(firsts).size).toBe(PEERS.length);
		expect(roundOrder(PEERS, PEERS.length)).toEqual([...PEERS]);
		for (const peer of PEERS) {
			if (peer.ours) expect(PEERS.find((p) => p.id === peer.ours).engine).toBe('ours');
		}
	});
});

describe('peers scene', () => {
	const box = { center: [10, 20, 5], size: [100, 50, 10] };
	const path = cameraPath(box);

	it('moves the Viewpoint’s Transform as Listing 3.3’s interpolator does, looping', () => {
		expect(translationAt(path, 0).map(Math.abs)).toEqual([0, 0, 0]);
		const half = translationAt(path, path.cycleInterval / 2);
		half.forEach((value, k) => expect(value).toBeCloseTo(path.travel[k] / 2, 12));
		const late = translationAt(path, path.cycleInterval * 1.25);
		late.forEach((value, k) => expect(value).toBeCloseTo(path.travel[k] / 4, 12));
	});

	it('writes the text cloud as the BinaryGeometry decodes, colours that round back to bytes', () => {
		const codes = Int16Array.from([-16383, 0, 16384, 123, -4567, 32]);
		const decoded = dequantize(codes, box);
		const written = pointText(codes, box).split(' ').map(Number);
		written.forEach((value, i) => expect(Math.abs(value - decoded[i])).toBeLessThan(1e-6));
		const bytes = Uint8Array.from([0, 1, 106, 127, 128, 254, 255]);
		const colors = colorText(bytes).split(' ').map(Number);
		expect(colors.map((c) => Math.round(c * 255))).toEqual([...bytes]);
		const text = peerScene({
			title: 't',
			geometry: `<PointSet><Coordinate point="${pointText(codes, box)}"/><Color color="${colorText(bytes.subarray(0, 6))}"/></PointSet>`,
			pointProperties: { scale: 30, attenuation: [1, 0, 0.01] },
			path,
		});
		const document = parseX3D(text, { registry: new NodeRegistry(allNodeTypes) });
		const types = [];
		const walk = (node) => {
			types.push(node.type);
			for (const child of node.childNodes()) walk(child);
		};
		walk(document.scenes[0].root);
		expect(types).toEqual(
			expect.arrayContaining(['Transform', 'Viewpoint', 'PointProperties', 'PointSet']),
		);
		expect(types).not.toContain('TimeSensor');
	});
});

describe('peers ratios', () => {
	// Frame times along the path vary several-fold; a peer twice as slow as ours at
	// every camera time, with rounds and frames listed in different orders.
	const times = [
		[0.5, 5.5],
		[2.5, 7.5],
	];
	const pathCost = (time) => 10 + 40 * Math.abs(Math.sin(time));
	const samples = [];
	for (const [round, row] of times.entries()) {
		for (const [frame, time] of row.entries()) {
			samples.push({
				peer: 'ours',
				round,
				frame,
				time,
				wallMs: pathCost(time) * (1 + round),
				gpuMs: 1,
			});
		}
	}
	for (const [round, row] of [...times.entries()].reverse()) {
		for (const [frame, time] of [...row.entries()].reverse()) {
			samples.push({
				peer: 'slow',
				round,
				frame,
				time,
				wallMs: 2 * pathCost(time) * (1 + round),
				gpuMs: null,
			});
		}
	}

	it('divides frames of the same round and camera time, whatever their order', () => {
		expect(pairedRatio(samples, 'ours', 'slow')).toEqual({ ratio: 0.5, pairs: 4 });
		expect(pairedRatio(samples, 'slow', 'ours').ratio).toBe(2);
		// Unpaired by time the ratio would be off: ours' frames in list order over slow's.
		const unpaired = samples
			.filter((s) => s.peer === 'ours')
			.map((s, i) => s.wallMs / samples.filter((t) => t.peer === 'slow')[i].wallMs);
		expect(unpaired.some((r) => Math.abs(r - 0.5) > 0.05)).toBe(true);
	});

	it('leaves out frames without a partner and GPU times the peer lacks', () => {
		const missing = samples.filter((s) => !(s.peer === 'slow' && s.round === 1 && s.frame === 0));
		expect(pairedRatio(missing, 'ours', 'slow')).toEqual({ ratio: 0.5, pairs: 3 });
		expect(pairedRatio(samples, 'ours', 'slow', 'gpuMs')).toEqual({ ratio: NaN, pairs: 0 });
	});

	it('pairs load times by round', () => {
		const loads = [
			{ peer: 'ours', round: 0, ms: 100 },
			{ peer: 'ours', round: 1, ms: 300 },
			{ peer: 'slow', round: 1, ms: 1200 },
			{ peer: 'slow', round: 0, ms: 400 },
		];
		expect(pairedLoadRatio(loads, 'ours', 'slow')).toEqual({ ratio: 0.25, pairs: 2 });
	});

	it('compares each peer’s frames with its own engine’s at the same times', () => {
		const black = new Uint8Array(16);
		const lit = Uint8Array.from([0, 0, 0, 255, 60, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]);
		const peers = [
			{ id: 'ours', engine: 'ours' },
			{ id: 'same', ours: 'ours' },
			{ id: 'other', ours: 'ours' },
		];
		const errors = imageErrors(
			peers,
			new Map([
				['ours', [lit, black]],
				['same', [lit, black]],
				['other', [black, black]],
			]),
			{ width: 2, height: 2 },
		);
		expect(errors[0]).toMatchObject({ against: null, drawn: [true, false] });
		expect(errors[1]).toMatchObject({ rmse: 0, psnr: Infinity, differing: 0 });
		// One channel off by 60 in one of 8 pixels (24 channels).
		expect(errors[2].rmse).toBeCloseTo(Math.sqrt(3600 / 24), 12);
		expect(errors[2].differing).toBe(1 / 8);
		expect(errors[2].psnr).toBeCloseTo(20 * Math.log10(255 / errors[2].rmse), 12);

		const summaries = peerSummaries({
			peers: [{ id: 'ours' }, { id: 'slow', ours: 'ours' }],
			samples,
			loads: [],
			errors: [],
			setups: {},
		});
		expect(summaries[1].ratio).toEqual({ ratio: 0.5, pairs: 4 });
		expect(summaries[0].ratio).toBeNull();
	});
});
