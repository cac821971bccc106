// One octree node's files: Int16 positions quantised over the node's own
// box as X3DOM decodes them (docs/point-octree.md), sRGB bytes, Int8 normals
// and one file per extra attribute.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { rowWords, scatterRows } from './rows.js';
import { scratch } from './scratch.js';

/** How 16-bit colour fields map to sRGB bytes, decided once over the whole input (see README). */
export const COLOR_RULES = {
	/** every value ≤ 255: 8-bit values stored in 16-bit fields */
	byte: (v) => v,
	/** every low byte 0: v = byte · 256 */
	high: (v) => v >>> 8,
	/** true 16-bit: the nearest byte, 65535 → 255 */
	scale: (v) => Math.round((v * 255) / 65535),
};

const tables = new Map();
/** The rule as a lookup table of every 16-bit value. */
function colorTable(rule) {
	if (!tables.has(rule))
		tables.set(
			rule,
			Uint8Array.from({ length: 65536 }, (_, v) => COLOR_RULES[rule](v)),
		);
	return tables.get(rule);
}

/** The colour rule from the input's statistics: the largest value, and whether any low byte is set. */
export function colorRuleOf({ max, lowBits }) {
	if (max <= 255) return 'byte';
	if (!lowBits) return 'high';
	return 'scale';
}

/** A file-name-safe form of an attribute name. */
export function fileNameOf(name) {
	return name.replace(/[^A-Za-z0-9_-]/g, '_');
}

/** [min x, min y, min z, max x, max y, max z] of x y z triples. */
function boxOf(position) {
	let x0 = Infinity;
	let y0 = Infinity;
	let z0 = Infinity;
	let x1 = -Infinity;
	let y1 = -Infinity;
	let z1 = -Infinity;
	for (let i = 0; i < position.length; i += 3) {
		const x = position[i];
		const y = position[i + 1];
		const z = position[i + 2];
		if (x < x0) x0 = x;
		if (x > x1) x1 = x;
		if (y < y0) y0 = y;
		if (y > y1) y1 = y;
		if (z < z0) z0 = z;
		if (z > z1) z1 = z;
	}
	return [x0, y0, z0, x1, y1, z1];
}

/**
 * Axis k of x y z triples (relative to `origin`) quantised over [center − size/2, center + size/2]
 * into `coords`; returns the largest error.
 */
function quantizeAxis(position, k, origin, center, size, coords) {
	let error = 0;
	if (!(size > 0)) {
		for (let i = k; i < position.length; i += 3)
			error = Math.max(error, Math.abs(position[i] - origin - center));
		return error;
	}
	const f = 32767 / size;
	const g = size / 32767;
	for (let i = k; i < position.length; i += 3) {
		const p = position[i] - origin;
		const v = Math.round((p - center) * f);
		coords[i] = v;
		const e = Math.abs(center + v * g - p);
		if (e > error) error = e;
	}
	return error;
}

/** quantizeAxis for the three axes in one pass (every size > 0), the same arithmetic. */
function quantize(position, origin, center, size, coords) {
	const [ox, oy, oz] = origin;
	const [cx, cy, cz] = center;
	const fx = 32767 / size[0];
	const fy = 32767 / size[1];
	const fz = 32767 / size[2];
	const gx = size[0] / 32767;
	const gy = size[1] / 32767;
	const gz = size[2] / 32767;
	let ex = 0;
	let ey = 0;
	let ez = 0;
	for (let i = 0; i < position.length; i += 3) {
		const x = position[i] - ox;
		const y = position[i + 1] - oy;
		const z = position[i + 2] - oz;
		const u = Math.round((x - cx) * fx);
		const v = Math.round((y - cy) * fy);
		const w = Math.round((z - cz) * fz);
		coords[i] = u;
		coords[i + 1] = v;
		coords[i + 2] = w;
		const a = Math.abs(cx + u * gx - x);
		const b = Math.abs(cy + v * gy - y);
		const c = Math.abs(cz + w * gz - z);
		if (a > ex) ex = a;
		if (b > ey) ey = b;
		if (c > ez) ez = c;
	}
	return Math.max(ex, ey, ez);
}

/**
 * Writes the node's files under `dir/n/` and returns its summary.
 * @param {object} job  { outDir, origin, colorRule, codec, specs, attributeFiles }
 * @param {string} name
 * @param {Uint8Array} rows  the bucket's rows (rows.js)
 * @param {{ source: Uint32Array, target: Uint32Array, levelCounts: number[] }} order
 *   the node's points: row `source[j]` goes to place `target[j]` (levelOrder)
 */
export function writeNode(job, name, rows, { source, target, levelCounts }) {
	const n = source.length;
	const { codec } = job;
	// The node's rows in its own order (one random access per point), then its columns: each
	// of them is then a file as it is, and every loop below reads memory in order.
	// Node-sized arrays are reused from node to node: fresh ones would be zeroed and
	// page-faulted in by the kernel (about a third of writing a node, measured).
	const nodeRows = scratch('node rows', Uint8Array, n * codec.stride);
	scatterRows(rowWords(rows), rowWords(nodeRows), source, target, codec.stride >>> 2);
	const { arrays } = codec.columns(nodeRows, n, 'node');
	const position = arrays.position;
	// Each loop in a function of its own: V8 compiles small functions' loops far better.
	const bounds = boxOf(position);
	// p − origin rounds monotonically, so the box of the relative positions is the box minus origin.
	const min = [0, 1, 2].map((k) => bounds[k] - job.origin[k]);
	const max = [0, 1, 2].map((k) => bounds[k + 3] - job.origin[k]);
	const coords = scratch('node coords', Int16Array, n * 3);
	const center = [0, 1, 2].map((k) => (min[k] + max[k]) / 2);
	const size = [0, 1, 2].map((k) => max[k] - min[k]);
	let error = 0;
	if (size.every((v) => v > 0)) error = quantize(position, job.origin, center, size, coords);
	else {
		coords.fill(0); // an axis of size 0 is all zeros
		for (let k = 0; k < 3; k++)
			error = Math.max(error, quantizeAxis(position, k, job.origin[k], center[k], size[k], coords));
	}
	const base = join(job.outDir, 'n', name);
	writeFileSync(`${base}.pos.bin`, coords);
	const files = { pos: `n/${name}.pos.bin` };
	if (arrays.color) {
		writeFileSync(`${base}.rgb.bin`, mapColors(arrays.color, colorTable(job.colorRule)));
		files.rgb = `n/${name}.rgb.bin`;
	}
	if (arrays.normal) {
		writeFileSync(`${base}.nrm.bin`, unitBytes(arrays.normal));
		files.nrm = `n/${name}.nrm.bin`;
	}
	for (const spec of job.specs)
		if (spec.key.startsWith('a:'))
			writeFileSync(`${base}.${job.attributeFiles[spec.key.slice(2)]}.bin`, arrays[spec.key]);
	return { name, count: n, levelCounts, min, max, error, files };
}

/** sRGB bytes of the 16-bit colour values, by the colour rule's table. */
function mapColors(color, table) {
	const rgb = scratch('node rgb', Uint8Array, color.length);
	for (let i = 0; i < color.length; i++) rgb[i] = table[color[i]];
	return rgb;
}

/** Normals as BinaryGeometry's Int8 (n / |n| · 127). */
function unitBytes(normals) {
	const out = scratch('node normals', Int8Array, normals.length);
	for (let i = 0; i < normals.length; i += 3) {
		const length = Math.hypot(normals[i], normals[i + 1], normals[i + 2]) || 1;
		for (let k = 0; k < 3; k++) out[i + k] = Math.round((normals[i + k] / length) * 127);
	}
	return out;
}
