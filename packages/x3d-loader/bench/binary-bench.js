// BinaryGeometry: from ArrayBuffers in memory to a drawable three.js object,
// and (in headless Chromium) the upload. Prints main-thread times and GPU
// bytes per point; numbers are printed, never asserted.
//   node packages/x3d-loader/bench/binary-bench.js [--points 10000000] [--runs 7] [--no-browser]
// The buffers reach the loader through THREE.Cache (FileLoader returns a cached
// ArrayBuffer without fetching), so the time is the loader's own work. Two
// layouts: tight (Int16×3 + Uint8×3, 9 bytes a point) and padded to 4 values
// (`coord.bin+8`, `color.bin+4`, 12 bytes, as X3DOM's own data).
import { parseArgs } from 'node:util';
import { Cache } from 'three';
import { openHarness } from '@pointprops/test/harness';
import { X3DLoader } from '../src/index.js';
import { benchScene, cloudBuffers, fileNames } from './binary-bench-data.js';

const { values } = parseArgs({
	options: {
		points: { type: 'string', default: '10000000' },
		runs: { type: 'string', default: '7' },
		'no-browser': { type: 'boolean', default: false },
	},
});
const points = Number(values.points);
const runs = Number(values.runs);
const base = 'http://bench.invalid/';
const median = (list) => list.slice().sort((a, b) => a - b)[Math.floor(list.length / 2)];
const ms = (value, digits = 1) => `${value.toFixed(digits)} ms`;
const perPoint = (bytes) => (bytes / points).toFixed(2);

console.log(
	`BinaryGeometry bench: ${points.toLocaleString()} points, Int16 positions, Uint8 colours`,
);
for (const padded of [false, true]) {
	const { coord, color } = cloudBuffers(points, padded);
	const [coordName, colorName] = fileNames(padded);
	Cache.enabled = true;
	Cache.add(`file:${base}${coordName}`, coord);
	Cache.add(`file:${base}${colorName}`, color);
	const time = async (options) => {
		const times = [];
		let result;
		for (let run = 0; run < runs; run++) {
			const loader = new X3DLoader().setOptions(options);
			const start = performance.now();
			result = await loader.parse(benchScene(points, padded), base, `${base}cloud.x3d`);
			times.push(performance.now() - start);
		}
		// The first run compiles the code: the warm median is reported, the cold run next to it.
		return { warm: median(times.slice(1)), cold: times[0], stats: result.stats };
	};
	const declared = await time({});
	const data = await time({ binaryBounds: 'data' });
	const fileBytes = coord.byteLength + color.byteLength;
	console.log(
		`Node, ${padded ? 'padded (+8, +4)' : 'tight'}: ArrayBuffers → drawable ${ms(declared.warm, 2)} warm median (cold ${ms(declared.cold)}); ` +
			`binaryBounds 'data' ${ms(data.warm)}; GPU bytes per point ${perPoint(declared.stats.gpuBytes)} (file ${perPoint(fileBytes)})`,
	);
	Cache.clear();
}
console.log(
	'  for comparison: three.js PointsMaterial with Float32 positions and colours 24 bytes a point; Potree 16',
);

if (!values['no-browser']) {
	const harness = await openHarness({
		entry: new URL('./binary-bench-page.js', import.meta.url),
		timeout: 600_000,
	});
	try {
		console.log(`browser: ${harness.webgl.renderer}`);
		const report = (name, out) =>
			console.log(
				`browser, ${name}: ${out.loadMs !== undefined ? `ArrayBuffers → drawable ${ms(out.loadMs, 2)} (cold ${ms(out.coldLoadMs)}); ` : ''}` +
					`compile ${ms(out.compileMs, 0)}, first render (upload, 1 point drawn) ${ms(out.firstRenderMs, 0)}, next ${ms(out.nextRenderMs)}; ` +
					`${perPoint(out.gpuBytes)} GPU bytes a point${out.released !== undefined ? `, CPU copies released: ${out.released}` : ''}`,
			);
		report('tight', await harness.call('binary', { points, runs, padded: false }));
		report('padded', await harness.call('binary', { points, runs, padded: true }));
		report('Float32 PointsMaterial', await harness.call('float32', { points }));
	} finally {
		await harness.close();
	}
}
