// One octree node's files: Int16 positions quantised over the node's own
// box as X3DOM decodes them (docs/point-octree.md), sRGB bytes, Int8 normals
// and one file of every extra attribute, one after the other.
import { closeSync, openSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ARRAY_TYPES } from './columns.js';
import { scratch } from './scratch.js';
import { lap } from './stages.js';
import { writeParts } from './write-parts.js';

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
export function colorTable(rule) {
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

/**
 * Where each extra attribute lies in a node's attribute file of `count` points: the attributes
 * one after the other, in the schema's order, each tightly packed and starting at a multiple of
 * 8 bytes, and the file a whole number of 8-byte words (a typed array of any type can view it
 * in place, and the whole file). The one place this is decided: the
 * node files are written by it and the scene's URLs (`file#offset+stride`) name it.
 * @param {{ name: string, type: string, components: number }[]} attributes
 * @param {number} count
 * @returns {{ blocks: { name: string, offset: number, stride: number }[], bytes: number }}
 */
export function attributeLayout(attributes, count) {
	let at = 0;
	const blocks = attributes.map(({ name, type, components }) => {
		const stride = ARRAY_TYPES[type].BYTES_PER_ELEMENT * components;
		const block = { name, offset: at, stride };
		at += Math.ceil((stride * count) / 8) * 8;
		return block;
	});
	return { blocks, bytes: at };
}

/**
 * Writes the node's files under `dir/n/` and returns its summary.
 * @param {object} job  { outDir, origin, schema }
 * @param {string} name
 * @param {import('./kernels.js').NodeOrder} node  its points in their level order; `columns`
 *   makes the files' contents (kernels.js)
 */
export function writeNode(job, name, { source, levelCounts, columns }) {
	const { coords, min, max, error, arrays, rgb } = columns(job.origin);
	const base = join(job.outDir, 'n', name);
	writeFileSync(`${base}.pos.bin`, coords);
	const files = { pos: `n/${name}.pos.bin` };
	if (rgb) {
		writeFileSync(`${base}.rgb.bin`, rgb);
		files.rgb = `n/${name}.rgb.bin`;
	}
	if (arrays.normal) {
		writeFileSync(`${base}.nrm.bin`, unitBytes(arrays.normal));
		files.nrm = `n/${name}.nrm.bin`;
	}
	if (job.schema.attributes.length) {
		writeAttributes(`${base}.att.bin`, job.schema.attributes, arrays, source.length);
		files.att = `n/${name}.att.bin`;
	}
	lap('node: files');
	return { name, count: source.length, levelCounts, min, max, error, files };
}

const PADDING = new Uint8Array(8);

/** The node's attribute file (attributeLayout). */
function writeAttributes(path, attributes, arrays, count) {
	const parts = [];
	let at = 0;
	const { blocks, bytes } = attributeLayout(attributes, count);
	for (const { name, offset } of blocks) {
		if (offset > at) parts.push(PADDING.subarray(0, offset - at));
		const a = arrays[`a:${name}`];
		parts.push(new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
		at = offset + a.byteLength;
	}
	if (bytes > at) parts.push(PADDING.subarray(0, bytes - at)); // a whole number of 8-byte words
	const fd = openSync(path, 'w');
	try {
		writeParts(fd, parts);
	} finally {
		closeSync(fd);
	}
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
