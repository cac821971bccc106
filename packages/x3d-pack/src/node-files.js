// One octree node's files: Int16 positions quantised over the node's own
// box as X3DOM decodes them (docs/point-octree.md), sRGB bytes, Int8 normals
// and one file per extra attribute.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { scatter } from './gather.js';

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

/** local[target[j]·3 + k] = position[source[j]·3 + k] − origin; returns [min, max] of those. */
function relativeAxis(position, source, target, k, origin, local) {
	let lo = Infinity;
	let hi = -Infinity;
	for (let j = 0; j < source.length; j++) {
		const p = position[source[j] * 3 + k] - origin;
		local[target[j] * 3 + k] = p;
		if (p < lo) lo = p;
		if (p > hi) hi = p;
	}
	return [lo, hi];
}

/** Axis k of `local` quantised over [center − size/2, center + size/2] into `coords`; returns the largest error. */
function quantizeAxis(local, k, center, size, coords) {
	const n = local.length / 3;
	let error = 0;
	if (!(size > 0)) {
		for (let j = 0; j < n; j++) error = Math.max(error, Math.abs(local[j * 3 + k] - center));
		return error;
	}
	const f = 32767 / size;
	const g = size / 32767;
	for (let j = 0; j < n; j++) {
		const p = local[j * 3 + k];
		const v = Math.round((p - center) * f);
		coords[j * 3 + k] = v;
		const e = Math.abs(center + v * g - p);
		if (e > error) error = e;
	}
	return error;
}

/** rgb[target[j]] = table[color[source[j]]], per channel. */
function mapColors(from, rgb, source, target, table) {
	for (let j = 0; j < source.length; j++) {
		const i = source[j] * 3;
		const o = target[j] * 3;
		rgb[o] = table[from[i]];
		rgb[o + 1] = table[from[i + 1]];
		rgb[o + 2] = table[from[i + 2]];
	}
}

/**
 * Writes the node's files under `dir/n/` and returns its summary.
 * @param {object} job  { outDir, origin, colorRule, schema, specs }
 * @param {string} name
 * @param {import('./columns.js').Columns} columns
 * @param {{ source: Uint32Array, target: Uint32Array, levelCounts: number[] }} order
 *   the node's points, read in the order of `source`, each written to its place `target` (levelOrder)
 */
export function writeNode(job, name, columns, { source, target, levelCounts }) {
	const n = source.length;
	// Each loop in a function of its own: V8 compiles small functions' loops far better.
	const local = new Float64Array(n * 3);
	const min = [0, 0, 0];
	const max = [0, 0, 0];
	for (let k = 0; k < 3; k++) {
		const range = relativeAxis(columns.arrays.position, source, target, k, job.origin[k], local);
		min[k] = range[0];
		max[k] = range[1];
	}
	const coords = new Int16Array(n * 3);
	let error = 0;
	for (let k = 0; k < 3; k++)
		error = Math.max(error, quantizeAxis(local, k, (min[k] + max[k]) / 2, max[k] - min[k], coords));
	const base = join(job.outDir, 'n', name);
	writeFileSync(`${base}.pos.bin`, coords);
	const files = { pos: `n/${name}.pos.bin` };
	if (columns.arrays.color) {
		const table = colorTable(job.colorRule);
		const from = columns.arrays.color;
		const rgb = new Uint8Array(n * 3);
		mapColors(from, rgb, source, target, table);
		writeFileSync(`${base}.rgb.bin`, rgb);
		files.rgb = `n/${name}.rgb.bin`;
	}
	if (columns.arrays.normal) {
		const from = columns.arrays.normal;
		const out = new Int8Array(n * 3);
		for (let j = 0; j < n; j++) {
			const i = source[j] * 3;
			const o = target[j] * 3;
			const length = Math.hypot(from[i], from[i + 1], from[i + 2]) || 1;
			for (let k = 0; k < 3; k++) out[o + k] = Math.round((from[i + k] / length) * 127);
		}
		writeFileSync(`${base}.nrm.bin`, out);
		files.nrm = `n/${name}.nrm.bin`;
	}
	for (const spec of job.specs) {
		if (!spec.key.startsWith('a:')) continue;
		const attribute = spec.key.slice(2);
		const from = columns.arrays[spec.key];
		const c = spec.components;
		const out = new spec.ArrayType(n * c);
		scatter(from, out, source, target, c);
		writeFileSync(`${base}.${job.attributeFiles[attribute]}.bin`, out);
	}
	return { name, count: n, levelCounts, min, max, error, files };
}
