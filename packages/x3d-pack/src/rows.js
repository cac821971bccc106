// Points as rows between the passes: one row of `stride` bytes per point, every
// value of a point together. The spill files hold rows, and a bucket is sorted
// by moving rows: one random access per point instead of one per column, which
// is what a permutation costs most (see ../README.md, "Numbers"). A bucket is
// read by the build as positions (in Morton order, for every pass); when a
// node is written, its rows are gathered into its own level order (one random
// access per point) and made the columns its files hold, by `fields` (in
// WebAssembly: kernels.js).
//
// LAS and LAZ rows are the point records themselves, as the file stores them
// (padded to 4 bytes; laz-perf decodes into them directly): the decode pass
// then never builds columns at all. Other inputs (PLY, text, points in memory)
// decode to columns, interleaved into rows of their own.
import { COLOR_AT, convertField, lasFields } from './inputs/records.js';

/**
 * @typedef {object} RowCodec
 * @property {number} stride  bytes per row, a multiple of 4
 * @property {(columns: import('./columns.js').Columns) => Uint8Array} [fromColumns]  rows of
 *   columns (for inputs that decode to columns)
 * @property {number} [colorAt]  byte offset of the Uint16 r g b in a row, when there are colours
 * @property {RowField[]} fields  where the value columns (every column but positions) lie in a row: a node's columns are made
 *   from them in WebAssembly (kernels.js, nodeColumns)
 * @property {{ las?: number[] }} rowPositions  how a row holds its x y z: `las` (scale x y z,
 *   offset x y z) for LAS records (Int32 X Y Z first), else three Float64 first
 *
 * @typedef {object} RowField  one value column in the rows
 * @property {string} key
 * @property {any} ArrayType  of the column
 * @property {number} components
 * @property {number} at  byte offset in the row
 * @property {number} [size]  bytes per point when the column is the row's bytes (one byte:
 *   (byte >> shift) & mask)
 * @property {number} [mask]
 * @property {number} [shift]
 * @property {(rows: Uint8Array, count: number, out: any) => void} [convert]  else: the column
 *   computed from the rows
 */

/** Every column but positions. */
const valueSpecs = (specs) => specs.filter((s) => s.key !== 'position');

/** LAS record stride: the record length padded to 4 bytes. */
export const lasStride = (recordLength) => (recordLength + 3) & ~3;

/**
 * @param {object} source  a reader's source (kind 'las' for LAS, LAZ, COPC)
 * @param {import('./columns.js').ColumnSpec[]} specs
 * @returns {RowCodec}
 */
export function rowCodec(source, specs) {
	return source.kind === 'las' ? lasCodec(source, specs) : columnsCodec(specs);
}

function lasCodec(source, specs) {
	const stride = lasStride(source.recordLength);
	const valueColumns = valueSpecs(specs);
	const byKey = new Map(valueColumns.map((s) => [s.key, s]));
	const fields = lasFields(source, valueColumns).map((f) => {
		const { ArrayType, components } = byKey.get(f.key);
		const convert = f.field
			? (rows, count, out) => convertField(rows, out, count, stride, f.at, f.field)
			: undefined;
		return { ...f, ArrayType, components, convert };
	});
	return {
		stride,
		fields,
		rowPositions: { las: [...source.scale, ...source.offset] },
		colorAt: specs.some((s) => s.key === 'color') ? COLOR_AT[source.format] : undefined,
	};
}

/** Columns interleaved: each at an offset aligned to its element size, positions first. */
function columnsCodec(specs) {
	let at = 0;
	const fields = specs.map((s) => {
		const bpe = s.ArrayType.BYTES_PER_ELEMENT;
		at = Math.ceil(at / bpe) * bpe;
		const field = { ...s, at, bpe };
		at += bpe * s.components;
		return field;
	});
	const stride = Math.ceil(at / 8) * 8;
	const color = fields.find((f) => f.key === 'color');
	const valueFields = fields.filter((f) => f.key !== 'position');
	return {
		stride,
		fields: valueFields.map(({ key, ArrayType, components, at, bpe }) => ({
			key,
			ArrayType,
			components,
			at,
			size: bpe * components,
			mask: 255,
			shift: 0,
		})),
		rowPositions: {},
		colorAt: color?.at,
		fromColumns(columns) {
			const rows = new Uint8Array(columns.count * stride);
			for (const f of fields) {
				const view = new f.ArrayType(rows.buffer, 0, (columns.count * stride) / f.bpe);
				interleave(
					columns.arrays[f.key],
					view,
					columns.count,
					stride / f.bpe,
					f.at / f.bpe,
					f.components,
				);
			}
			return rows;
		},
	};
}

function interleave(from, view, count, step, first, c) {
	for (let i = 0; i < count; i++)
		for (let k = 0; k < c; k++) view[i * step + first + k] = from[i * c + k];
}

/**
 * to's rows j = from's rows order[j] (rows of `words` 32-bit words; `to` has room for them).
 * @param {Uint32Array} from
 * @param {Uint32Array} to
 * @param {Uint32Array} order
 * @param {number} words
 * @param {number} [at]  first row of `to` written
 */
export function gatherRows(from, to, order, words, at = 0) {
	for (let j = 0; j < order.length; j++) {
		const i = order[j] * words;
		const o = (at + j) * words;
		for (let k = 0; k < words; k++) to[o + k] = from[i + k];
	}
}

/** A Uint32Array over the rows (their byte offset and stride are multiples of 4). */
export const rowWords = (rows) =>
	new Uint32Array(rows.buffer, rows.byteOffset, rows.byteLength >>> 2);
