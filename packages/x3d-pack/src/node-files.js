// One octree node's files: Int16 positions quantised over the node's own
// box as X3DOM decodes them (docs/point-octree.md), sRGB bytes, Int8 normals
// and one file per extra attribute.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { scratch } from './scratch.js';
import { lap } from './stages.js';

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

/** A file-name-safe form of an attribute name. */
export function fileNameOf(name) {
	return name.replace(/[^A-Za-z0-9_-]/g, '_');
}

/**
 * Writes the node's files under `dir/n/` and returns its summary.
 * @param {object} job  { outDir, origin, specs, attributeFiles }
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
	for (const spec of job.specs)
		if (spec.key.startsWith('a:'))
			writeFileSync(`${base}.${job.attributeFiles[spec.key.slice(2)]}.bin`, arrays[spec.key]);
	lap('node: files');
	return { name, count: source.length, levelCounts, min, max, error, files };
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
