// Round trips of x3d-pack: the input read by an independent reader (laspy,
// in Python; see laspy-oracle.py), packed, loaded back with X3DLoader, and
// every decoded point matched with an input point.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';
import { pack } from '@pointprops/x3d-pack';

const ORACLE = fileURLToPath(new URL('./laspy-oracle.py', import.meta.url));
const PYTHON = process.env.PYTHON ?? 'python3';

/** Fails (never skips) when the oracle cannot run, naming the fix. */
export function requireLaspy() {
	try {
		execFileSync(PYTHON, ['-c', 'import laspy, lazrs, numpy'], { stdio: 'pipe' });
	} catch (error) {
		const reason = String(error.stderr ?? error.message)
			.trim()
			.split('\n')
			.pop();
		throw new Error(
			`x3d-pack's round-trip tests read the inputs with laspy (the independent oracle), and ${PYTHON} cannot import laspy, lazrs and numpy (${reason}): ` +
				`install them with \`${PYTHON} -m pip install laspy lazrs numpy\` (.ci/run does this)`,
			{ cause: error },
		);
	}
}

/** A COPC copy of a LAS 1.4 file, written by copclib (fails naming the fix when copclib is missing). */
export function writeCopc(file, out) {
	try {
		execFileSync(PYTHON, ['-c', 'import copclib'], { stdio: 'pipe' });
	} catch (error) {
		throw new Error(
			`x3d-pack's COPC round trip writes its input with copclib, which ${PYTHON} cannot import: install it with \`${PYTHON} -m pip install copclib\` (.ci/run does this)`,
			{ cause: error },
		);
	}
	execFileSync(PYTHON, [ORACLE, 'copc', file, out], { stdio: 'pipe' });
}

/** Writes the generated LAS/LAZ files (formats 0–3 and 6–8, three Extra Bytes VLRs) into `dir`; returns their names. */
export function writeLasFiles(dir) {
	return JSON.parse(execFileSync(PYTHON, [ORACLE, 'write', dir], { encoding: 'utf8' }));
}

const DTYPES = {
	'<f8': Float64Array,
	'<f4': Float32Array,
	'|u1': Uint8Array,
	'|i1': Int8Array,
	'<u2': Uint16Array,
	'<i2': Int16Array,
	'<u4': Uint32Array,
	'<i4': Int32Array,
};

/** Every point of a LAS/LAZ file as laspy reads it: { count, fields: { x, y, z, rgb?, intensity, …, Extra Bytes } }. */
export function laspyRead(file) {
	const dir = mkdtempSync(join(tmpdir(), 'laspy-'));
	try {
		execFileSync(PYTHON, [ORACLE, 'dump', file, join(dir, 'points')], { stdio: 'pipe' });
		const header = JSON.parse(readFileSync(join(dir, 'points.json'), 'utf8'));
		const bytes = readFileSync(join(dir, 'points.bin'));
		const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
		const fields = {};
		for (const [name, { dtype, offset, length }] of Object.entries(header.fields)) {
			const ArrayType = DTYPES[dtype];
			if (!ArrayType) throw new Error(`laspy-oracle: dtype ${dtype} of ${name}`);
			fields[name] = new ArrayType(buffer, offset, length);
		}
		return { ...header, fields };
	} finally {
		rmSync(dir, { recursive: true, force: true });
	}
}

/** The sRGB bytes x3d-pack should write for 16-bit colour fields (README: colours). */
export function expectedColors(rgb) {
	let max = 0;
	let low = false;
	for (const v of rgb) {
		if (v > max) max = v;
		if (v & 255) low = true;
	}
	const rule = max <= 255 ? (v) => v : !low ? (v) => v / 256 : (v) => Math.round((v / 65535) * 255);
	return {
		rule: max <= 255 ? 'byte' : !low ? 'high' : 'scale',
		colors: Uint8Array.from(rgb, rule),
	};
}

/**
 * Packs `input` into a temporary folder, serves it, loads it with X3DLoader
 * and reads every drawn point back (all Points objects, visible or not).
 */
export async function packAndLoad(input, options = {}) {
	const out = mkdtempSync(join(tmpdir(), 'x3d-pack-test-'));
	const report = await pack(input, { output: out, workers: 2, ...options });
	const server = await startServer({ root: out });
	try {
		const name = report.scene.split('/').pop();
		// 'static': the plain X3D scene graph, every node and chunk (not streamed under a budget).
		const loaded = await new X3DLoader()
			.setOptions({ pointOctrees: 'static', ...options.loaderOptions })
			.loadAsync(server.url + name);
		return { out, report, loaded, points: decodedPoints(loaded.scene) };
	} finally {
		await server.close();
	}
}

/** Decoded positions (float64, world), half quantisation steps, colours and attributes of every Points object. */
export function decodedPoints(scene) {
	scene.updateMatrixWorld(true);
	const objects = [];
	scene.traverse((o) => o.isPoints && objects.push(o));
	const count = objects.reduce((n, o) => n + o.geometry.attributes.position.count, 0);
	const positions = new Float64Array(count * 3);
	const tolerance = new Float64Array(count * 3);
	const colors = objects.every((o) => o.geometry.attributes.color)
		? new Uint8Array(count * 3)
		: null;
	const names = objects.length
		? Object.keys(objects[0].geometry.attributes).filter((n) => n !== 'position' && n !== 'color')
		: [];
	const attributes = {};
	for (const name of names)
		attributes[name] = new Float64Array(count * objects[0].geometry.attributes[name].itemSize);
	let at = 0;
	for (const o of objects) {
		const { position, color } = o.geometry.attributes;
		const e = o.matrixWorld.elements;
		const step = [
			Math.hypot(e[0], e[1], e[2]),
			Math.hypot(e[4], e[5], e[6]),
			Math.hypot(e[8], e[9], e[10]),
		];
		const v = position.array;
		const divisor = position.normalized ? 32767 : 1;
		for (let i = 0; i < position.count; i++) {
			const x = v[i * position.itemSize] / divisor;
			const y = v[i * position.itemSize + 1] / divisor;
			const z = v[i * position.itemSize + 2] / divisor;
			const j = (at + i) * 3;
			positions[j] = e[0] * x + e[4] * y + e[8] * z + e[12];
			positions[j + 1] = e[1] * x + e[5] * y + e[9] * z + e[13];
			positions[j + 2] = e[2] * x + e[6] * y + e[10] * z + e[14];
			for (let k = 0; k < 3; k++) tolerance[j + k] = step[k] / 32767 / 2;
		}
		if (colors) colors.set(color.array, at * 3);
		for (const name of names) {
			const a = o.geometry.attributes[name];
			if (!a) throw new Error(`a Points object has no attribute ${name}`);
			attributes[name].set(a.array, at * a.itemSize);
		}
		at += position.count;
	}
	return { count, positions, tolerance, colors, attributes, objects };
}

/**
 * Matches every decoded point with an input point lying within half a
 * quantisation step on each axis (plus float64 rounding) whose colour and
 * attributes are equal; each input point is used once.
 * @param {{ count: number, positions: Float64Array, colors?: Uint8Array, attributes: Record<string, ArrayLike<number>> }} expected
 *   attributes as the loader holds them (Float64 ones rounded to float32)
 * @returns {{ unmatched: number, first: string | null, match: Int32Array }}  match: decoded → input index
 */
export function matchPoints(expected, decoded) {
	let maxTolerance = 0;
	for (const t of decoded.tolerance) maxTolerance = Math.max(maxTolerance, t);
	const cell = Math.max(maxTolerance * 4, 1e-9);
	const grid = new Map();
	const keyOf = (x, y, z) =>
		Math.floor(x / cell) * 73856093 +
		Math.floor(y / cell) * 19349663 +
		Math.floor(z / cell) * 83492791;
	const p = expected.positions;
	for (let i = 0; i < expected.count; i++) {
		const key = keyOf(p[i * 3], p[i * 3 + 1], p[i * 3 + 2]);
		let list = grid.get(key);
		if (!list) grid.set(key, (list = []));
		list.push(i);
	}
	const used = new Uint8Array(expected.count);
	const match = new Int32Array(decoded.count).fill(-1);
	const names = Object.keys(expected.attributes);
	let unmatched = 0;
	let first = null;
	const q = decoded.positions;
	for (let j = 0; j < decoded.count; j++) {
		const x = q[j * 3];
		const y = q[j * 3 + 1];
		const z = q[j * 3 + 2];
		let found = -1;
		search: for (let dx = -1; dx <= 1; dx++)
			for (let dy = -1; dy <= 1; dy++)
				for (let dz = -1; dz <= 1; dz++) {
					const list = grid.get(keyOf(x + dx * cell, y + dy * cell, z + dz * cell));
					if (!list) continue;
					for (const i of list) {
						if (used[i]) continue;
						let ok = true;
						for (let k = 0; k < 3 && ok; k++) {
							const d = Math.abs(q[j * 3 + k] - p[i * 3 + k]);
							ok =
								d <= decoded.tolerance[j * 3 + k] * (1 + 1e-6) + Math.abs(p[i * 3 + k]) * 2 ** -50;
						}
						if (ok && expected.colors)
							for (let k = 0; k < 3 && ok; k++)
								ok = expected.colors[i * 3 + k] === decoded.colors[j * 3 + k];
						for (const name of names) {
							if (!ok) break;
							const e = expected.attributes[name];
							const d = decoded.attributes[name];
							const c = e.length / expected.count;
							for (let k = 0; k < c && ok; k++) ok = e[i * c + k] === d[j * c + k];
						}
						if (ok) {
							found = i;
							break search;
						}
					}
				}
		if (found < 0) {
			unmatched++;
			first ??= `decoded point ${j} (${x}, ${y}, ${z}) matches no input point`;
		} else {
			used[found] = 1;
			match[j] = found;
		}
	}
	return { unmatched, first, match };
}

const metadataValue = (set, name) => set.value.find((m) => m.name === name)?.value;

/** The x3d-pack metadata of a loaded scene and of the node each Points object belongs to. */
export function octreeMetadata(scene, objects) {
	let root = null;
	scene.traverse((o) => {
		if (o.userData.x3d?.metadata?.name === 'x3d-pack') root = o;
	});
	const set = root.userData.x3d.metadata;
	const cube = metadataValue(set, 'cube');
	const origin = root.position.toArray();
	const nodes = objects.map((points) => {
		let o = points;
		while (o && o.userData.x3d?.metadata?.name !== 'x3d-pack:node') o = o.parent;
		const m = o.userData.x3d.metadata;
		return {
			name: o.name,
			levelCounts: metadataValue(m, 'levelCounts'),
			levelSpacing: metadataValue(m, 'levelSpacing'),
			spacing: metadataValue(m, 'spacing')[0],
			leaf:
				!o.children.some((c) => c.type === 'Group' && c.userData.x3d?.type === 'LOD') &&
				!hasChildNodes(o),
		};
	});
	return {
		root: Object.fromEntries(set.value.map((m) => [m.name, m.value])),
		cube: { min: cube.slice(0, 3).map((v, k) => v + origin[k]), size: cube[3] },
		nodes,
	};
}

function hasChildNodes(group) {
	let found = false;
	group.traverse((o) => {
		if (o !== group && o.userData.x3d?.metadata?.name === 'x3d-pack:node') found = true;
	});
	return found;
}

/** The box of node `name` of the root cube (Potree names: r, then child digits (x << 2) | (y << 1) | z). */
export function nodeBox(cube, name) {
	const min = [...cube.min];
	let size = cube.size;
	for (const digit of name.slice(1)) {
		size /= 2;
		for (let k = 0; k < 3; k++) if (Number(digit) & (4 >> k)) min[k] += size;
	}
	return { min, size };
}
