// x3d-pack's other inputs and outputs: COPC, PLY (binary double and float,
// ASCII, normals, extra properties), XYZ and CSV text with a column mapping,
// points in memory, the single layout and the X3DOM page. The oracles are
// laspy (COPC) and the values the tests wrote.
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pack } from '@pointprops/x3d-pack';
import {
	expectedColors,
	laspyRead,
	matchPoints,
	octreeMetadata,
	packAndLoad,
	requireLaspy,
	writeCopc,
	writeLasFiles,
} from '../support/pack-roundtrip.js';

let dir;
const outputs = [];
beforeAll(() => {
	dir = mkdtempSync(join(tmpdir(), 'x3d-pack-inputs-'));
});
afterAll(() => {
	for (const d of [dir, ...outputs]) rmSync(d, { recursive: true, force: true });
});

/** A seeded generator, so that failures repeat. */
function random(seed) {
	let s = seed >>> 0;
	return () => {
		s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
		return s / 2 ** 32;
	};
}

/** A cloud: a wavy surface far from the origin (float32 would lose its decimals), colours, an id. */
function cloud(n, seed = 1) {
	const rand = random(seed);
	const positions = new Float64Array(n * 3);
	const colors = new Uint8Array(n * 3);
	const id = new Uint32Array(n);
	for (let i = 0; i < n; i++) {
		const x = rand() * 300;
		const y = rand() * 200;
		positions[i * 3] = 652_000.123 + x;
		positions[i * 3 + 1] = 5_410_000.456 + y;
		positions[i * 3 + 2] = 120 + 5 * Math.sin(x / 20) * Math.cos(y / 30) + rand() * 0.5;
		for (let k = 0; k < 3; k++) colors[i * 3 + k] = Math.floor(rand() * 256);
		id[i] = i;
	}
	return { count: n, positions, colors, id };
}

function expectAllMatched(expected, points) {
	expect(points.count).toBe(expected.count);
	const { unmatched, first } = matchPoints(expected, points);
	expect(first).toBe(null);
	expect(unmatched).toBe(0);
}

function writePLY(
	file,
	{ count, positions, colors, id },
	{ format = 'binary_little_endian', positionType = 'double', normals } = {},
) {
	const header = [
		'ply',
		`format ${format} 1.0`,
		'comment written by x3d-pack tests',
		`element vertex ${count}`,
		...['x', 'y', 'z'].map((a) => `property ${positionType} ${a}`),
		...(normals ? ['nx', 'ny', 'nz'].map((a) => `property float ${a}`) : []),
		'property uchar red',
		'property uchar green',
		'property uchar blue',
		'property uint id',
		'element face 0',
		'property list uchar int vertex_indices',
		'end_header',
		'',
	].join('\n');
	if (format === 'ascii') {
		const lines = [];
		for (let i = 0; i < count; i++)
			lines.push(
				[
					...positions.subarray(i * 3, i * 3 + 3),
					...(normals ? normals.subarray(i * 3, i * 3 + 3) : []),
					...colors.subarray(i * 3, i * 3 + 3),
					id[i],
				].join(' '),
			);
		writeFileSync(file, header + lines.join('\n') + '\n');
		return;
	}
	const size = (positionType === 'double' ? 24 : 12) + (normals ? 12 : 0) + 3 + 4;
	const body = Buffer.alloc(count * size);
	for (let i = 0, at = 0; i < count; i++) {
		for (let k = 0; k < 3; k++) {
			if (positionType === 'double') body.writeDoubleLE(positions[i * 3 + k], at + k * 8);
			else body.writeFloatLE(positions[i * 3 + k], at + k * 4);
		}
		at += positionType === 'double' ? 24 : 12;
		if (normals) for (let k = 0; k < 3; k++, at += 4) body.writeFloatLE(normals[i * 3 + k], at);
		for (let k = 0; k < 3; k++) body[at++] = colors[i * 3 + k];
		body.writeUInt32LE(id[i], at);
		at += 4;
	}
	writeFileSync(file, Buffer.concat([Buffer.from(header, 'latin1'), body]));
}

describe('x3d-pack inputs', { timeout: 60_000 }, () => {
	it('COPC (written by copclib): every point, read through its hierarchy', async () => {
		requireLaspy();
		const las = mkdtempSync(join(dir, 'copc-'));
		const [name] = writeLasFiles(las).filter((n) => n.startsWith('f7'));
		const file = join(las, 'cloud.copc.laz');
		writeCopc(join(las, name), file);
		const oracle = laspyRead(file);
		const { out, report, points } = await packAndLoad(file, { leafPoints: 100 });
		outputs.push(out);
		const positions = new Float64Array(oracle.count * 3);
		for (let i = 0; i < oracle.count; i++)
			['x', 'y', 'z'].forEach((a, k) => (positions[i * 3 + k] = oracle.fields[a][i]));
		const attributes = {
			intensity: oracle.fields.intensity,
			classification: oracle.fields.classification,
			gpsTime: Float32Array.from(oracle.fields.gpsTime),
		};
		expect(report.notes).toEqual([]);
		expectAllMatched(
			{
				count: oracle.count,
				positions,
				colors: expectedColors(oracle.fields.rgb).colors,
				attributes,
			},
			points,
		);
	});

	it('binary PLY with double positions, normals, an extra uint property and a face element', async () => {
		const c = cloud(20_000, 2);
		const normals = new Float32Array(c.count * 3);
		for (let i = 0; i < c.count; i++) normals[i * 3 + 2] = 1;
		const file = join(dir, 'double.ply');
		writePLY(file, c, { normals });
		const { out, report, points } = await packAndLoad(file, { leafPoints: 500 });
		outputs.push(out);
		expect(report.attributes).toEqual([{ name: 'id', type: 'Uint32', components: 1 }]);
		expect(report.nodes).toBeGreaterThan(4);
		// Normals are BinaryGeometry's own (Int8), drawn only where points are lit; the files hold them.
		expect(readdirSync(join(out, 'n')).some((f) => f.endsWith('.nrm.bin'))).toBe(true);
		expectAllMatched(
			{
				count: c.count,
				positions: c.positions,
				colors: c.colors,
				attributes: { id: Float32Array.from(c.id) },
			},
			points,
		);
		// Float64 positions 10⁶ from the origin: the offset is in the Transform, the error stays at the quantisation's.
		expect(report.origin[1]).toBeGreaterThan(5_400_000);
		expect(report.quantizationError).toBeLessThan(0.01);
	});

	it('binary PLY with float positions, and ASCII PLY', async () => {
		const c = cloud(5000, 3);
		const asFloat = { ...c, positions: Float64Array.from(c.positions, Math.fround) };
		writePLY(join(dir, 'float.ply'), c, { positionType: 'float' });
		writePLY(join(dir, 'ascii.ply'), c, { format: 'ascii' });
		for (const [name, expected] of [
			['float.ply', asFloat],
			['ascii.ply', c],
		]) {
			const { out, points } = await packAndLoad(join(dir, name), { leafPoints: 300 });
			outputs.push(out);
			expectAllMatched(
				{
					count: c.count,
					positions: expected.positions,
					colors: c.colors,
					attributes: { id: Float32Array.from(c.id) },
				},
				points,
			);
		}
	});

	it('XYZ with a header line, and CSV with a column mapping, comments and a skipped column', async () => {
		const c = cloud(30_000, 4);
		const rounded = Float64Array.from(c.positions, (v) => Number(v.toFixed(3)));
		const lines = ['# survey export', 'X Y Z R G B'];
		const csv = ['# id;x;y;z;unused;r;g;b'];
		for (let i = 0; i < c.count; i++) {
			const p = [0, 1, 2].map((k) => rounded[i * 3 + k].toFixed(3));
			const rgb = [...c.colors.subarray(i * 3, i * 3 + 3)];
			lines.push([...p, ...rgb].join(' '));
			csv.push([c.id[i], ...p, 'n/a', ...rgb].join(';'));
		}
		writeFileSync(join(dir, 'cloud.xyz'), lines.join('\n') + '\n');
		writeFileSync(join(dir, 'cloud.csv'), csv.join('\r\n') + '\r\n');
		const xyz = await packAndLoad(join(dir, 'cloud.xyz'), { leafPoints: 2000 });
		outputs.push(xyz.out);
		expectAllMatched(
			{ count: c.count, positions: rounded, colors: c.colors, attributes: {} },
			xyz.points,
		);
		const csvRun = await packAndLoad(join(dir, 'cloud.csv'), {
			columns: ['id:Uint32', 'x', 'y', 'z', '-', 'r', 'g', 'b'],
			leafPoints: 2000,
		});
		outputs.push(csvRun.out);
		expect(csvRun.report.attributes).toEqual([{ name: 'id', type: 'Uint32', components: 1 }]);
		expectAllMatched(
			{
				count: c.count,
				positions: rounded,
				colors: c.colors,
				attributes: { id: Float32Array.from(c.id) },
			},
			csvRun.points,
		);
	});

	it('points in memory, with colours and attributes', async () => {
		const c = cloud(40_000, 5);
		const intensity = Uint16Array.from(c.id, (i) => (i * 7) % 65536);
		const { out, report, points } = await packAndLoad(
			{ positions: c.positions, colors: c.colors, attributes: { id: c.id, intensity } },
			{ leafPoints: 1000, name: 'memory' },
		);
		outputs.push(out);
		expect(report.scene.endsWith('memory.x3d')).toBe(true);
		expectAllMatched(
			{
				count: c.count,
				positions: c.positions,
				colors: c.colors,
				attributes: { id: Float32Array.from(c.id), intensity },
			},
			points,
		);
	});

	it("stageTimes: the workers' time per step, within the run's", async () => {
		const c = cloud(20_000, 8);
		const out = mkdtempSync(join(tmpdir(), 'x3d-pack-stages-'));
		outputs.push(out);
		const points = { positions: c.positions, colors: c.colors, attributes: { id: c.id } };
		const report = await pack(points, { output: join(out, 'o'), workers: 2, stageTimes: true });
		const steps = Object.keys(report.stageTimes);
		for (const step of ['decode', 'build: sampling and level orders', 'node: files'])
			expect(steps).toContain(step);
		const values = Object.values(report.stageTimes);
		expect(values.every((s) => s >= 0)).toBe(true);
		expect(values.reduce((a, b) => a + b, 0)).toBeLessThanOrEqual(2 * report.seconds.total);
		const plain = await pack(points, { output: join(out, 'plain') });
		expect(plain.stageTimes).toBeUndefined();
	});

	it('the single layout: one level-ordered BinaryGeometry, every prefix one point per cell', async () => {
		const c = cloud(20_000, 6);
		const { out, report, points, loaded } = await packAndLoad(
			{ positions: c.positions, colors: c.colors, attributes: { id: c.id } },
			{ layout: 'single', html: true },
		);
		outputs.push(out);
		expect(points.objects).toHaveLength(1);
		const { match } = matchPoints(
			{
				count: c.count,
				positions: c.positions,
				colors: c.colors,
				attributes: { id: Float32Array.from(c.id) },
			},
			points,
		);
		expect(match.every((i) => i >= 0)).toBe(true);
		const { root, nodes, cube } = octreeMetadata(loaded.scene, points.objects);
		expect(root.layout).toEqual(['single']);
		const { levelCounts, levelSpacing } = nodes[0];
		expect(levelCounts.at(-1)).toBe(c.count);
		expect(root.spacing[0]).toBe(levelSpacing.at(-1));
		levelCounts.slice(0, -1).forEach((prefix, k) => {
			const seen = new Set();
			let twice = 0;
			for (let j = 0; j < prefix; j++) {
				const i = match[j];
				const key = [0, 1, 2]
					.map((a) => Math.floor((c.positions[i * 3 + a] - cube.min[a]) / levelSpacing[k]))
					.join();
				if (seen.has(key)) twice++;
				seen.add(key);
			}
			expect(twice, `level ${k}`).toBe(0);
		});
		// The X3DOM page shows the scene.
		const html = readFileSync(report.html, 'utf8');
		expect(html).toMatch(/x3dom-full\.js/);
		expect(html).toMatch(/<inline url="cloud\.x3d">/);
		expect(existsSync(join(out, 'n', 'r.pos.bin'))).toBe(true);
	});
});
