// The x3d-pack command line: a summary with the quantisation error in input
// units, an X3DOM page with --html, exit code 1 and the input's error (file,
// byte) on bad input, 2 and the usage on bad arguments.
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const cli = fileURLToPath(new URL('../../packages/x3d-pack/src/cli.js', import.meta.url));
const appendBug = fileURLToPath(new URL('../fixtures/las/append-bug.laz', import.meta.url));
let dir;
beforeAll(() => {
	dir = mkdtempSync(join(tmpdir(), 'x3d-pack-cli-'));
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function run(...args) {
	try {
		const { stdout, stderr } = await promisify(execFile)(process.execPath, [cli, ...args], {
			cwd: dir,
		});
		return { code: 0, stdout, stderr };
	} catch (error) {
		return { code: error.code, stdout: error.stdout, stderr: error.stderr };
	}
}

describe('x3d-pack CLI', { timeout: 60_000 }, () => {
	it('packs a LAZ file, prints what it wrote, and the X3DOM page shows it', async () => {
		const { code, stdout } = await run(appendBug, '-o', 'out', '--html', '--workers', '2');
		expect(code).toBe(0);
		expect(stdout).toMatch(/out\/append-bug\.x3d \(and .*out\/append-bug\.html\)/);
		expect(stdout).toMatch(/37,805 points in \d+ nodes/);
		expect(stdout).toMatch(/offset 698500 6259621 \d+ \(a float64 Transform\)/);
		expect(stdout).toMatch(/max quantisation error 0\.0\d+ \(input units\)/);
		expect(stdout).toMatch(/colours: 16-bit fields holding byte · 256: the high byte/);
		expect(stdout).toMatch(/Deviation \(Uint16\), confidence \(Uint8\)/);
		expect(readdirSync(join(dir, 'out')).sort()).toEqual([
			'append-bug.html',
			'append-bug.x3d',
			'h',
			'n',
		]);
		expect(readFileSync(join(dir, 'out', 'append-bug.html'), 'utf8')).toMatch(
			/<inline url="append-bug\.x3d">/,
		);
	});

	it('bad input: exit code 1, the error names file and byte, nothing written', async () => {
		writeFileSync(join(dir, 'bad.las'), Buffer.concat([Buffer.from('LASF'), Buffer.alloc(300)]));
		const { code, stderr } = await run('bad.las', '-o', 'bad-out');
		expect(code).toBe(1);
		expect(stderr.trim()).toBe('x3d-pack: bad.las at byte 24: LAS version 0.0 is not 1.0–1.4');
		expect(existsSync(join(dir, 'bad-out')) ? readdirSync(join(dir, 'bad-out')) : []).toEqual([]);
	});

	it('bad arguments: exit code 2 and the usage', async () => {
		const { code, stderr } = await run('--nope');
		expect(code).toBe(2);
		expect(stderr).toMatch(/usage: x3d-pack <input/);
		expect((await run(appendBug)).code).toBe(2);
	});
});
