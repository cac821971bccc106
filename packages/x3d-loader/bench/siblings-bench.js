// Wide scenes: `count` sibling elements of one kind (the fuzz campaign's graphs
// family), parsed and built in Node. Prints the time to the X3D node tree, the
// time to the three.js scene, the peak of heap + external + array buffers over
// the start (sampled every 2 ms) and what the result holds after a GC.
//   node --expose-gc packages/x3d-loader/bench/siblings-bench.js [--count 100000] [--element box|transform|group] [--runs 3]
import { parseArgs } from 'node:util';
import { X3DLoader } from '../src/index.js';
import { Diagnostics } from '../src/core/diagnostics.js';

const ELEMENTS = {
	box: '<Shape><Box/></Shape>',
	transform: "<Transform translation='1 0 0'/>",
	group: '<Group/>',
};
const { values } = parseArgs({
	options: {
		count: { type: 'string', default: '100000' },
		element: { type: 'string', default: 'box' },
		runs: { type: 'string', default: '3' },
	},
});
const element = ELEMENTS[values.element];
if (!element) throw new Error(`--element: one of ${Object.keys(ELEMENTS).join(', ')}`);
const text = `<X3D version='4.0'><Scene>${element.repeat(Number(values.count))}</Scene></X3D>`;
const gc = globalThis.gc ?? (() => {});
if (!globalThis.gc) console.log('(run with node --expose-gc for the memory columns)');
const used = () => {
	const m = process.memoryUsage();
	return m.heapUsed + m.external + m.arrayBuffers;
};
const MB = (bytes) => `${(bytes / 1e6).toFixed(0)} MB`;

console.log(`${values.count} × ${element}: ${MB(text.length)} of text`);
for (let run = 0; run < Number(values.runs); run++) {
	const loader = new X3DLoader();
	gc();
	const base = used();
	let peak = base;
	const sampler = setInterval(() => (peak = Math.max(peak, used())), 2);
	const t0 = performance.now();
	loader.parseDocument(text, 'siblings.x3d', new Diagnostics({}));
	const t1 = performance.now();
	const result = await loader.parse(text, '', 'siblings.x3d');
	const t2 = performance.now();
	clearInterval(sampler);
	peak = Math.max(peak, used());
	gc();
	console.log(
		`run ${run + 1}: node tree ${(t1 - t0).toFixed(0)} ms, parse + build ${(t2 - t1).toFixed(0)} ms, ` +
			`peak +${MB(peak - base)}, held after ${MB(used() - base)}; ` +
			`${result.scene.children.length} objects, ${result.warnings.length} warning(s)`,
	);
}
