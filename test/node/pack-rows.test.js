// x3d-pack's rows in WebAssembly (src/kernels.js): the bucketing of the decode pass and of the
// splits (bucketRows) against the JavaScript it replaced (test/support/octree-reference.js,
// bucketOrder), and the positions it makes of LAS records and of column rows (rows.js).
import { describe, expect, it } from 'vitest';
import { bucketRows } from '../../packages/x3d-pack/src/kernels.js';
import { columnSpecs } from '../../packages/x3d-pack/src/columns.js';
import { rowCodec } from '../../packages/x3d-pack/src/rows.js';
import { bucketOrder } from '../support/octree-reference.js';

/** A seeded generator, so that failures repeat. */
function random(seed) {
	let s = seed >>> 0;
	return () => {
		s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
		return s / 2 ** 32;
	};
}

// LAS point format 3 records (34 bytes, rows of 36): X Y Z Int32 first, then a marker word.
const source = {
	kind: 'las',
	format: 3,
	recordLength: 34,
	scale: [0.01, 0.01, 0.001],
	offset: [635000, 848000, 400],
	extraBytes: [],
};
const codec = rowCodec(source, columnSpecs({ color: true, normal: false, attributes: [] }));

/** n records: a surface with a dense clump, points on the box's faces and beyond it. */
function records(n, seed) {
	const rand = random(seed);
	const rows = new Uint8Array(n * codec.stride);
	const words = new Int32Array(rows.buffer);
	for (let i = 0; i < n; i++) {
		const w = (i * codec.stride) / 4;
		const clump = rand() < 0.3;
		words[w] = clump ? 150_000 + Math.floor(rand() * 10) : Math.floor(rand() * 300_000);
		words[w + 1] = clump ? 80_000 : Math.floor(rand() * 300_000) - (i % 97 === 0 ? 400_000 : 0);
		words[w + 2] = Math.floor(rand() * 60_000);
		words[w + 3] = i; // the row's index, to see where it went
	}
	return rows;
}

const positionsOf = (rows, n) =>
	Float64Array.from({ length: n * 3 }, (_, j) => {
		const i = Math.floor(j / 3);
		const k = j % 3;
		return (
			new Int32Array(rows.buffer)[(i * codec.stride) / 4 + k] * source.scale[k] + source.offset[k]
		);
	});

describe('x3d-pack rows in WebAssembly', () => {
	const box = { min: [635000, 848000, 400], size: 3000 };
	for (const [what, bits, exclude] of [
		['one bucket (no partition)', 0, -1],
		['the decode pass: 3 levels below the root', 3, -1],
		['a split past depth 7: one level, one row left out', 1, 1234],
		['two counting passes (7 levels)', 7, -1],
		['the last row left out', 2, 4999],
	])
		it(`${what}: the rows in the reference's order, its runs, the box`, () => {
			const n = 5000;
			const rows = records(n, bits + 10);
			const positions = positionsOf(rows, n);
			const reference = bucketOrder(positions, box, bits, exclude);
			const cells = bits ? { ...box, bits } : null;
			const sent = bucketRows(rows, n, codec, cells, exclude);
			expect(sent.nonFinite).toBe(-1);
			const marks = new Int32Array(
				sent.sorted.buffer,
				sent.sorted.byteOffset,
				sent.sorted.length / 4,
			);
			const order = Array.from(
				{ length: reference.order.length },
				(_, j) => marks[(j * codec.stride) / 4 + 3],
			);
			expect(order).toEqual(reference.order);
			expect(sent.runs).toEqual(reference.runs);
			expect(reference.runs.length).toBeGreaterThan(bits ? 3 : 0);
			for (let k = 0; k < 3; k++) {
				const axis = positions.filter((_, j) => j % 3 === k);
				expect(sent.min[k]).toBe(Math.min(...axis));
				expect(sent.max[k]).toBe(Math.max(...axis));
			}
		});

	it('a coordinate that is not finite is found, with its row and value', () => {
		// Rows of columns (PLY, text, memory): x y z as Float64 first.
		const columns = rowCodec(
			{ kind: 'text' },
			columnSpecs({ color: false, normal: false, attributes: [] }),
		);
		const n = 100;
		const positions = Float64Array.from({ length: n * 3 }, (_, j) => j * 0.5);
		positions[41 * 3 + 2] = Infinity;
		positions[77 * 3] = NaN;
		const rows = columns.fromColumns({ count: n, arrays: { position: positions } });
		expect(bucketRows(rows, n, columns, null, -1)).toEqual({ nonFinite: 41, value: Infinity });
		positions[41 * 3 + 2] = 1;
		const again = columns.fromColumns({ count: n, arrays: { position: positions } });
		const sent = bucketRows(again, n, columns, null, -1);
		expect(sent.nonFinite).toBe(77);
		expect(sent.value).toBeNaN();
	});
});
