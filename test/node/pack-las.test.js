// x3d-pack round trips of LAS and LAZ: the real samples and files laspy writes
// (point formats 0–3 and 6–8, LAS 1.2, 1.3 and 1.4, 8-bit, byte·256 and
// 16-bit colours, three Extra Bytes VLRs), read by laspy (the oracle), packed,
// loaded with X3DLoader and matched point by point: within half a
// quantisation step, colours and every attribute exact, none lost.
import { mkdtempSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
	expectedColors,
	laspyRead,
	matchPoints,
	nodeBox,
	octreeMetadata,
	packAndLoad,
	requireLaspy,
	writeLasFiles,
} from '../support/pack-roundtrip.js';

const fixtures = fileURLToPath(new URL('../fixtures/las/', import.meta.url));
const LASPY_NAMES = new Set(['x', 'y', 'z', 'rgb']);
// The loader holds Float64 and 32-bit integer attributes as Float32 (the GPU reads no others).
const AS_FLOAT32 = new Set(['Float64', 'Int32', 'Uint32']);

let generated;
let generatedFiles;
const outputs = [];
beforeAll(() => {
	requireLaspy();
	generated = mkdtempSync(join(tmpdir(), 'x3d-pack-las-'));
	generatedFiles = writeLasFiles(generated);
});
afterAll(() => {
	for (const dir of [generated, ...outputs]) if (dir) rmSync(dir, { recursive: true, force: true });
});

/** Packs `file`, loads it and checks every point against laspy's reading; returns what the checks saw. */
async function roundTrip(file, options) {
	const oracle = laspyRead(file);
	const { out, report, loaded, points } = await packAndLoad(file, options);
	outputs.push(out);
	expect(loaded.warnings.map(String).filter((w) => !w.includes('unknown node LOD'))).toEqual([]);
	expect(points.count).toBe(oracle.count);
	expect(report.points).toBe(oracle.count);

	const types = Object.fromEntries(report.attributes.map((a) => [a.name, a.type]));
	const expectedNames = Object.keys(oracle.fields).filter((n) => !LASPY_NAMES.has(n));
	expect(Object.keys(types).sort()).toEqual(expectedNames.sort());
	for (const object of points.objects)
		expect(Object.keys(object.geometry.attributes).sort()).toEqual(
			['position', ...(oracle.fields.rgb ? ['color'] : []), ...expectedNames].sort(),
		);

	const positions = new Float64Array(oracle.count * 3);
	for (let i = 0; i < oracle.count; i++) {
		positions[i * 3] = oracle.fields.x[i];
		positions[i * 3 + 1] = oracle.fields.y[i];
		positions[i * 3 + 2] = oracle.fields.z[i];
	}
	const attributes = {};
	for (const name of expectedNames)
		attributes[name] = AS_FLOAT32.has(types[name])
			? Float32Array.from(oracle.fields[name])
			: oracle.fields[name];
	const colors = oracle.fields.rgb ? expectedColors(oracle.fields.rgb) : null;
	if (colors) expect(report.colorRule).toBe(colors.rule);
	const { unmatched, first, match } = matchPoints(
		{ count: oracle.count, positions, colors: colors?.colors, attributes },
		points,
	);
	expect(first).toBe(null);
	expect(unmatched).toBe(0);

	// The reported error is the largest |decoded − input| (and within half a step).
	let largest = 0;
	let halfStep = 0;
	for (let j = 0; j < points.count * 3; j++) {
		largest = Math.max(
			largest,
			Math.abs(points.positions[j] - positions[match[Math.floor(j / 3)] * 3 + (j % 3)]),
		);
		halfStep = Math.max(halfStep, points.tolerance[j]);
	}
	expect(report.quantizationError).toBeLessThanOrEqual(halfStep * (1 + 1e-9));
	expect(Math.abs(report.quantizationError - largest)).toBeLessThan(1e-6 + largest * 1e-3);
	return { oracle, report, points, match, positions, loaded, out };
}

/**
 * The level order: in each node, the first levelCounts[k] points lie in
 * distinct cells of levelSpacing[k] over the node's box (all levels of an
 * inner node; all but the last of a leaf, which may hold coincident points).
 */
function checkLevelOrder({ loaded, points, match, positions }) {
	const { cube, nodes, root } = octreeMetadata(loaded.scene, points.objects);
	let at = 0;
	let checked = 0;
	let duplicate = null;
	points.objects.forEach((object, o) => {
		const node = nodes[o];
		const box = nodeBox(cube, node.name);
		const n = object.geometry.attributes.position.count;
		expect(node.levelCounts.at(-1)).toBe(n);
		expect(node.spacing).toBeCloseTo(root.spacing[0] / 2 ** (node.name.length - 1), 9);
		let previous = -1;
		node.levelCounts.forEach((prefix, k) => {
			// Strictly increasing counts; each spacing is the box / 2^(j+1) of an increasing sub-level j.
			expect(prefix).toBeGreaterThan(node.levelCounts[k - 1] ?? 0);
			const j = Math.log2(box.size / node.levelSpacing[k]) - 1;
			expect(Math.abs(j - Math.round(j))).toBeLessThan(1e-9);
			expect(Math.round(j)).toBeGreaterThan(previous);
			previous = Math.round(j);
			if (node.leaf && k === node.levelCounts.length - 1) return;
			const cell = node.levelSpacing[k];
			const seen = new Map();
			for (let j = 0; j < prefix; j++) {
				const i = match[at + j];
				// A point on a cell boundary (to float64 rounding) may be counted in either cell: skipped.
				let key = '';
				let onBoundary = false;
				for (let a = 0; a < 3; a++) {
					const u = (positions[i * 3 + a] - box.min[a]) / cell;
					const f = u - Math.floor(u);
					if (f < 1e-7 || f > 1 - 1e-7) onBoundary = true;
					key += `${Math.floor(u)},`;
				}
				if (onBoundary) continue;
				if (seen.has(key))
					duplicate ??= `${node.name} level ${k} of ${node.levelCounts.length} (${node.levelCounts}): points ${j} and ${seen.get(key)} in one cell of ${cell}`;
				seen.set(key, j);
			}
			checked++;
		});
		at += n;
	});
	expect(duplicate).toBe(null);
	expect(checked).toBeGreaterThan(0);
}

describe('x3d-pack: LAS and LAZ round trips against laspy', { timeout: 60_000 }, () => {
	it('Autzen (LAZ 1.2, format 3, 110,000 points, 8-bit colours in 16-bit fields): every point, level order', async () => {
		const seen = await roundTrip(join(fixtures, 'autzen_trim.laz'), { hierarchyStep: 2 });
		expect(seen.report.nodes).toBeGreaterThan(10);
		expect(seen.report.chunks).toBeGreaterThan(0);
		expect(seen.report.crs.wkt).toMatch(/^PROJCS\["NAD_1983_HARN_Lambert_Conformal_Conic"/);
		expect(seen.report.crs.geoKeys.slice(0, 4)).toEqual([1, 1, 0, 21]);
		checkLevelOrder(seen);
	});

	it('the streaming loader (the default pointOctrees) reads the packed octree', async () => {
		const { out } = await packAndLoad(join(fixtures, 'autzen_trim.laz'), { hierarchyStep: 2 });
		outputs.push(out);
		const { startServer } = await import('@pointprops/test/harness');
		const { X3DLoader } = await import('@pointprops/x3d-loader');
		const server = await startServer({ root: out });
		try {
			const result = await new X3DLoader().loadAsync(`${server.url}autzen_trim.x3d`);
			expect(result.warnings.map(String)).toEqual([]);
			const clouds = [];
			result.scene.traverse(
				(o) => o.userData.x3d?.type === 'StreamingPointCloud' && clouds.push(o),
			);
			expect(clouds).toHaveLength(1);
			expect(clouds[0].userData.x3d).toMatchObject({ layout: 'octree', points: 110000 });
			result.dispose?.();
		} finally {
			await server.close();
		}
	});

	it('Autzen split into buckets and their ancestors (small memory budget)', async () => {
		// Every child kept however small (minChildPoints 0): nodes below the buckets' depth, 3.
		const seen = await roundTrip(join(fixtures, 'autzen_trim.laz'), {
			bucketPoints: 6000,
			maxBucketPoints: 15000,
			leafPoints: 500,
			minChildPoints: 0,
		});
		expect(seen.report.depth).toBeGreaterThan(3);
		checkLevelOrder(seen);
	});

	it('a cluster denser than a bucket at depth 7: split on, one level at a time, never loaded whole', async () => {
		// 6,000 points spread over a 1000-unit cube, 24,000 in a cube of 0.5 units (inside one depth-7 bucket).
		let seed = 12345;
		const random = () => (seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32;
		const count = 30_000;
		const positions = new Float64Array(count * 3);
		for (let i = 0; i < count; i++)
			for (let k = 0; k < 3; k++)
				positions[i * 3 + k] = i < 6000 ? random() * 1000 : 500.3 + random() * 0.5;
		const maxBucketPoints = 4000;
		const { out, report, loaded, points } = await packAndLoad(
			{ positions },
			{ bucketPoints: 1000, maxBucketPoints, leafPoints: 300 },
		);
		outputs.push(out);
		expect(report.largestBucket).toBeLessThanOrEqual(maxBucketPoints);
		expect(report.depth).toBeGreaterThan(8);
		expect(points.count).toBe(count);
		const { unmatched, first, match } = matchPoints({ count, positions, attributes: {} }, points);
		expect(first).toBe(null);
		expect(unmatched).toBe(0);
		checkLevelOrder({ loaded, points, match, positions });
	});

	it('append-bug (LAZ 1.4, format 8, byte·256 colours, NIR, two Extra Bytes VLRs)', async () => {
		const seen = await roundTrip(join(fixtures, 'append-bug.laz'), { leafPoints: 2000 });
		expect(seen.report.attributes.map((a) => a.name)).toEqual(
			expect.arrayContaining(['Deviation', 'confidence', 'nir']),
		);
		// The big offset is in the float64 Transform, never in the float32 data.
		expect(seen.report.origin[1]).toBeGreaterThan(6_259_000);
		checkLevelOrder(seen);
		// Three files a node (docs/point-octree.md, version 2): positions, colours, and every extra
		// attribute one after the other, each block a whole number of 8-byte words.
		const files = readdirSync(join(seen.out, 'n'));
		const nodes = files.filter((f) => f.endsWith('.pos.bin')).map((f) => f.slice(0, -8));
		expect(nodes.length).toBe(seen.report.nodes);
		expect(files.sort()).toEqual(
			nodes.flatMap((n) => ['att', 'pos', 'rgb'].map((e) => `${n}.${e}.bin`)).sort(),
		);
		const size = {
			Uint8: 1,
			Int8: 1,
			Uint16: 2,
			Int16: 2,
			Uint32: 4,
			Int32: 4,
			Float32: 4,
			Float64: 8,
		};
		for (const n of nodes) {
			const count = statSync(join(seen.out, 'n', `${n}.pos.bin`)).size / 6;
			const bytes = seen.report.attributes.reduce(
				(sum, a) => sum + Math.ceil((count * size[a.type] * a.components) / 8) * 8,
				0,
			);
			expect(statSync(join(seen.out, 'n', `${n}.att.bin`)).size, n).toBe(bytes);
		}
	});

	it('files laspy writes: formats 0, 1, 2, 3, 6, 7, 8, LAS 1.2/1.3/1.4, LAS and LAZ, three Extra Bytes VLRs', async () => {
		expect(generatedFiles).toHaveLength(8);
		for (const name of generatedFiles) {
			const seen = await roundTrip(join(generated, name), { leafPoints: 64, hierarchyStep: 2 });
			expect(seen.oracle.format).toBe(Number(name.slice(1, 2)));
			if (name.includes('eb-vlrs'))
				expect(seen.report.attributes.map((a) => `${a.name}:${a.type}`)).toEqual(
					expect.arrayContaining(['Deviation:Uint16', 'reflectance:Float64', 'amplitude:Float32']),
				);
			checkLevelOrder(seen);
		}
	}, 120_000);
});
