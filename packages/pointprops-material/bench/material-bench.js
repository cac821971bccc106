#!/usr/bin/env node
// PointPropertiesMaterial's cost in headless Chromium (SwiftShader without a GPU):
// every feature off against three.js's PointsMaterial, and each feature's extra
// cost, on the same points and camera path in the same run. Prints numbers; it
// asserts nothing (absolute times on a software rasterizer mean little, ratios do).
//
//   node packages/pointprops-material/bench/material-bench.js [--points 200000] [--frames 20] [--size 4] [--width 256] [--height 256]
//     [--only 'round,sphere depth']  (a comma-separated subset; the two baselines always run)
// The eye-dome lighting target: --points 1000000 --width 1280 --height 720 --only 'EDL,pick (after the frame)'
import { parseArgs } from 'node:util';
// The workspace's browser harness (test/harness); this script is not published.
import { openHarness } from '../../../test/harness/index.js';

const { values } = parseArgs({
	options: {
		points: { type: 'string', default: '200000' },
		frames: { type: 'string', default: '20' },
		size: { type: 'string', default: '4' },
		width: { type: 'string', default: '256' },
		height: { type: 'string', default: '256' },
		only: { type: 'string' },
	},
});
const { only, ...numbers } = values;
const settings = Object.fromEntries(
	Object.entries(numbers).map(([key, value]) => [key, Number(value)]),
);
// The two baselines every other line is compared with always run.
settings.only = only && [
	'three PointsMaterial',
	'all features off',
	...only.split(',').map((name) => name.trim()),
];

const median = (values) => {
	const sorted = [...values].sort((a, b) => a - b);
	const middle = sorted.length >> 1;
	return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

const harness = await openHarness({
	entry: new URL('./material-bench.page.js', import.meta.url),
	uncapped: true,
	timeout: 600_000,
});
try {
	const { renderer, results } = await harness.call('run', settings);
	// The first frame of each configuration compiles its program: dropped.
	const medians = new Map(results.map(({ name, times }) => [name, median(times.slice(1))]));
	const baseline = medians.get('three PointsMaterial');
	const off = medians.get('all features off');

	console.log(
		`material bench: ${settings.points} points, ${settings.frames} frames (first dropped), ${settings.size} px, ${settings.width}×${settings.height}`,
	);
	console.log(`renderer: ${renderer}; point size range ${harness.webgl.pointSizeRange.join('–')}`);
	console.log('');
	console.log(
		`${'configuration'.padEnd(44)}${'median ms'.padStart(10)}${'× Points'.padStart(10)}${'vs off'.padStart(16)}`,
	);
	const signed = (ms) => `${ms >= 0 ? '+' : ''}${ms.toFixed(1)} ms`;
	for (const [name, ms] of medians) {
		const isBaseline = name === 'three PointsMaterial' || name === 'all features off';
		const extra = isBaseline ? '' : signed(ms - off);
		console.log(
			`${name.padEnd(44)}${ms.toFixed(1).padStart(10)}${(ms / baseline).toFixed(2).padStart(10)}${extra.padStart(16)}`,
		);
	}
	console.log('');
	console.log(
		`all features off / PointsMaterial: ${(off / baseline).toFixed(3)}× (target ≤ 1.05×)`,
	);
	const [one, four] = ['sphere lighting, 1 light', 'sphere lighting, 4 lights'].map((name) =>
		medians.get(name),
	);
	if (one !== undefined && four !== undefined) {
		console.log(
			`per extra directional light (sphere lighting, 1 → 4): ${signed((four - one) / 3)}`,
		);
	}
	const edl = medians.get('EDL');
	if (edl !== undefined) {
		console.log(
			`EDL / all features off: ${(edl / off).toFixed(3)}× (target ≤ 1.3× at 1280×720 on 1 M points)`,
		);
	}
	const pick = medians.get('pick (after the frame)');
	if (pick !== undefined) {
		console.log(
			`pick / frame (all features off): ${(pick / off).toFixed(3)} (a pick answers within one frame when < 1)`,
		);
	}
	if (harness.errors.length) console.log(`page errors:\n${harness.errors.join('\n')}`);
} finally {
	await harness.close();
}
