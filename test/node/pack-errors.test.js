// x3d-pack on bad input: a clear error naming the file and the byte offset or
// line, and no output that looks complete (nor any partial folder); an
// interrupted run leaves the previous output as it was.
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pack } from '@pointprops/x3d-pack';

const autzen = readFileSync(
	fileURLToPath(new URL('../fixtures/las/autzen_trim.laz', import.meta.url)),
);
let dir;
beforeAll(() => {
	dir = mkdtempSync(join(tmpdir(), 'x3d-pack-errors-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** A LAS 1.2 file of point format 0, written here byte by byte (LAS 1.4 R15, Tables 3 and 7). */
function lasFile(count) {
	const header = Buffer.alloc(227);
	header.write('LASF', 0, 'latin1');
	header[24] = 1;
	header[25] = 2;
	header.writeUInt16LE(227, 94);
	header.writeUInt32LE(227, 96);
	header.writeUInt32LE(0, 100);
	header[104] = 0;
	header.writeUInt16LE(20, 105);
	header.writeUInt32LE(count, 107);
	for (let k = 0; k < 3; k++) {
		header.writeDoubleLE(0.01, 131 + 8 * k);
		header.writeDoubleLE(1000, 155 + 8 * k);
	}
	[1010, 1000, 1010, 1000, 1001, 1000].forEach((v, i) => header.writeDoubleLE(v, 179 + 8 * i));
	const records = Buffer.alloc(count * 20);
	for (let i = 0; i < count; i++) {
		records.writeInt32LE(i % 1000, i * 20);
		records.writeInt32LE(Math.floor(i / 1000) * 10, i * 20 + 4);
		records.writeInt32LE(i % 100, i * 20 + 8);
	}
	return Buffer.concat([header, records]);
}

/** Packs a file that should fail; returns the error, after checking that nothing was left behind. */
async function failure(name, bytes, options = {}) {
	const file = join(dir, name);
	writeFileSync(file, bytes);
	const output = join(dir, `out-${name}`);
	const error = await pack(file, { output, workers: 2, ...options }).then(
		() => null,
		(e) => e,
	);
	expect(error, `${name} packed without an error`).toBeInstanceOf(Error);
	expect(error.message).toContain(name);
	// No scene, no node files, no partial folder.
	expect(existsSync(output) ? readdirSync(output) : []).toEqual([]);
	return error;
}

describe('x3d-pack: bad input', { timeout: 60_000 }, () => {
	it('a LAS file of format 0 written here packs (the baseline of the cases below)', async () => {
		writeFileSync(join(dir, 'good.las'), lasFile(5000));
		const report = await pack(join(dir, 'good.las'), { output: join(dir, 'good'), workers: 2 });
		expect(report.points).toBe(5000);
		expect(report.quantizationError).toBeLessThan(0.005);
	});

	it('a truncated LAZ file: its chunk table is past the end', async () => {
		const error = await failure('cut.laz', autzen.subarray(0, 400_000));
		expect(error.message).toMatch(
			/cut\.laz at byte \d+: the LAZ chunk table should be at byte \d+, but the file has 400000 bytes \(truncated\?\)/,
		);
	});

	it('a LAZ file cut inside its points: the chunks run past the end', async () => {
		// The chunk table's offset still says where it was; keep the table's position inside the file.
		const cut = Buffer.concat([autzen.subarray(0, 300_000), Buffer.alloc(0)]);
		const error = await failure('cut-points.laz', cut);
		expect(error.message).toMatch(/at byte \d+/);
	});

	it('a header whose point count lies: LAS (more points than bytes) and LAZ (more than its chunks)', async () => {
		const las = lasFile(1000);
		las.writeUInt32LE(2000, 107);
		const e1 = await failure('lying.las', las);
		expect(e1.message).toMatch(
			/lying\.las at byte 107: the header says 2000 points of 20 bytes from byte 227, which needs 40227 bytes; the file has 20227/,
		);
		// More points than its 3 chunks of 50,000 hold: the chunk table tells.
		const laz = Buffer.from(autzen);
		laz.writeUInt32LE(200_000, 107);
		const e2 = await failure('lying.laz', laz);
		expect(e2.message).toMatch(
			/lying\.laz at byte 107: the header says 200000 points, the LAZ chunks hold 150000 \(the point count is wrong\)/,
		);
		// Fewer than they can hold: the last chunk decodes past its end, into points far out of the bounds.
		laz.writeUInt32LE(120_000, 107);
		const e3 = await failure('lying2.laz', laz);
		expect(e3.message).toMatch(
			/lying2\.laz at byte 548074: the LAZ chunk of points 100000–119999 decodes to [xyz] = .*, far outside the header's .*: the data is damaged, or the header's point count \(120000\) is larger than what the file holds/,
		);
	});

	it('an unknown point format', async () => {
		const las = lasFile(100);
		las[104] = 11;
		const error = await failure('format11.las', las);
		expect(error.message).toMatch(/format11\.las at byte 104: unknown point data record format 11/);
	});

	it('zero points', async () => {
		const error = await failure('empty.las', lasFile(0));
		expect(error.message).toMatch(/empty\.las at byte 107: the file holds no points/);
		const ply =
			'ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n';
		expect((await failure('empty.ply', ply)).message).toMatch(
			/empty\.ply:3: the file holds no points/,
		);
	});

	it('NaN in XYZ: the line', async () => {
		const lines = ['x y z', '1 2 3', '4 5 6', '7 8 9', '1 nan 3', '4 5 6'];
		const error = await failure('nan.xyz', lines.join('\n') + '\n');
		expect(error.message).toMatch(/nan\.xyz:5: column 2 \(y\) is 'nan', not a finite number/);
		const short = await failure('short.xyz', '1 2 3\n4 5\n');
		expect(short.message).toMatch(/short\.xyz:2: 2 columns, 3 expected/);
	});

	it('a PLY header that lies: binary (bytes) and ASCII (lines)', async () => {
		const head = (format, n) =>
			`ply\nformat ${format} 1.0\nelement vertex ${n}\nproperty double x\nproperty double y\nproperty double z\nend_header\n`;
		const body = Buffer.alloc(10 * 24);
		const binary = Buffer.concat([Buffer.from(head('binary_little_endian', 12)), body]);
		const e1 = await failure('lying.ply', binary);
		expect(e1.message).toMatch(
			/lying\.ply at byte 359: the header says 12 vertices of 24 bytes from byte 119, which needs 407 bytes; the file has 359/,
		);
		const ascii = head('ascii', 5) + '1 2 3\n4 5 6\n7 8 9\n';
		const e2 = await failure('lying-ascii.ply', ascii);
		expect(e2.message).toMatch(
			/lying-ascii\.ply:11: the header says 5 vertices, the file ends after 3 vertex lines/,
		);
		const word = head('ascii', 2) + '1 2 3\n4 x 6\n';
		expect((await failure('word.ply', word)).message).toMatch(
			/word\.ply:9: property y is 'x', not a finite number/,
		);
	});

	it('an interrupted run leaves the previous output as it was, and nothing partial', async () => {
		writeFileSync(join(dir, 'again.las'), lasFile(20_000));
		const output = join(dir, 'again');
		await pack(join(dir, 'again.las'), { output, workers: 2 });
		const before = readFileSync(join(output, 'again.x3d'), 'utf8');
		const controller = new AbortController();
		const error = await pack(join(dir, 'again.las'), {
			output,
			workers: 2,
			chunkPoints: 2000,
			signal: controller.signal,
			onProgress: () => controller.abort(),
		}).then(
			() => null,
			(e) => e,
		);
		expect(error?.name).toBe('AbortError');
		expect(readFileSync(join(output, 'again.x3d'), 'utf8')).toBe(before);
		expect(readdirSync(output).sort()).toEqual(['again.x3d', 'h', 'n']);
	});

	it('a bucket beyond the 4 GiB WebAssembly addresses is refused before anything is read into it', async () => {
		// 30 M points can only make one bucket when they lie closer together than the input's
		// resolution (or with maxBucketPoints raised): the build kernels then cannot hold it.
		const { buildBucket } = await import('../../packages/x3d-pack/src/kernels.js');
		let filled = false;
		const bucket = {
			count: 30_000_000,
			codec: { stride: 24, fields: [], rowPositions: {} }, // rows of x y z (Float64)
			box: { min: [0, 0, 0], size: 1 },
			depth: 17,
			maxDepth: 17,
			leafPoints: 8192,
		};
		expect(() =>
			buildBucket(
				bucket,
				() => (filled = true),
				() => {},
			),
		).toThrow(
			/a bucket of 30000000 points needs \d+ MiB of build memory, more than the 4 GiB WebAssembly addresses: lower maxBucketPoints, or thin/,
		);
		expect(filled).toBe(false);
		// A bucket that fits still builds, with the same module (the failed layout left it usable).
		const positions = Float64Array.of(0.1, 0.2, 0.3, 0.7, 0.8, 0.9);
		const nodes = [];
		buildBucket(
			{ ...bucket, count: 2, depth: 0, maxDepth: 17 },
			(rows) => new Float64Array(rows.buffer, rows.byteOffset, 6).set(positions),
			(e) => nodes.push([e.depth, Array.from(e.indices)]),
		);
		expect(nodes).toEqual([[0, [0, 1]]]);
	});

	it('options that count something must be whole numbers in range: named in the error, nothing written', async () => {
		for (const [key, value] of [
			['leafPoints', 0],
			['minChildPoints', -1],
			['minChildPoints', 1.5],
			['maxBucketPoints', Number.NaN],
			['workers', '2'],
		]) {
			const output = join(dir, `counts-${key}`);
			const error = await pack(join(dir, 'good.las'), { output, workers: 1, [key]: value }).then(
				() => null,
				(e) => e,
			);
			expect(error?.message, `${key} ${value}`).toMatch(
				new RegExp(`options\\.${key} must be a whole number from [01], not ${value}`),
			);
			expect(existsSync(output), key).toBe(false);
		}
	});

	it('an output folder holding other files is refused', async () => {
		const output = join(dir, 'busy');
		await pack(join(dir, 'good.las'), { output: join(output, 'sub'), workers: 1 });
		const error = await pack(join(dir, 'good.las'), { output, workers: 1 }).then(
			() => null,
			(e) => e,
		);
		expect(error.message).toMatch(/holds other files \(sub\)/);
	});
});
