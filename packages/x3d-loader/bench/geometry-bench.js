// IndexedFaceSet build time: a 316 × 316 quad grid (99,856 quads, creaseAngle
// smoothing), the geometry build alone (text parsed beforehand) and the whole load.
//   node packages/x3d-loader/bench/geometry-bench.js [--size 317] [--runs 5]
import { parseArgs } from 'node:util';
import { BuildContext, Diagnostics, X3DLoader } from '../src/index.js';

const { values } = parseArgs({
	options: { size: { type: 'string', default: '317' }, runs: { type: 'string', default: '5' } },
});
const n = Number(values.size);
const runs = Number(values.runs);

const points = [];
const index = [];
for (let j = 0; j < n; j++)
	for (let i = 0; i < n; i++) points.push(`${i} ${Math.sin(i * 0.1) * Math.cos(j * 0.1)} ${j}`);
for (let j = 0; j < n - 1; j++)
	for (let i = 0; i < n - 1; i++) {
		const v = i + j * n;
		index.push(`${v} ${v + n} ${v + n + 1} ${v + 1} -1`);
	}
const text = `<X3D><Scene><Shape><IndexedFaceSet creaseAngle="0.5" coordIndex="${index.join(' ')}"><Coordinate point="${points.join(' ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;

const median = (list) => list.slice().sort((a, b) => a - b)[Math.floor(list.length / 2)];
const loader = new X3DLoader();
const builds = [];
const loads = [];
for (let run = 0; run < runs; run++) {
	const diagnostics = new Diagnostics();
	const document = loader.parseDocument(text, 'bench.x3d', diagnostics);
	const context = new BuildContext({
		loader,
		diagnostics,
		scene: document.scenes[0],
		baseURL: '',
		shared: {},
	});
	const node = document.scenes[0].root.nodes('children')[0].fields.geometry;
	let start = performance.now();
	await context.geometry(node);
	builds.push(performance.now() - start);
	start = performance.now();
	await loader.parse(text);
	loads.push(performance.now() - start);
}
console.log(
	`IndexedFaceSet, ${((n - 1) ** 2).toLocaleString()} quads (${(text.length / 1e6).toFixed(1)} MB of text), ${runs} runs:`,
);
console.log(
	`  geometry build: median ${median(builds).toFixed(0)} ms (first ${builds[0].toFixed(0)} ms)`,
);
console.log(
	`  whole load (parse + build): median ${median(loads).toFixed(0)} ms (first ${loads[0].toFixed(0)} ms)`,
);
