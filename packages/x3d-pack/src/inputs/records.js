// LAS point records (raw bytes, as LAS stores them or laz-perf decodes them)
// to columns. Runs in workers.
import { allocateColumns } from '../columns.js';
import { STANDARD_LENGTH } from './las.js';

/** Byte offset of the r g b fields in the records of each point format that has them. */
export const COLOR_AT = { 2: 20, 3: 28, 5: 28, 7: 30, 8: 30, 10: 30 };

/**
 * @param {Uint8Array} bytes  `count` records, one every `stride` bytes (byte offset and stride
 *   multiples of 4: the fields are read through typed arrays, one loop per field)
 * @param {number} count
 * @param {object} source  from openLAS: format, recordLength, scale, offset, extraBytes
 * @param {import('../columns.js').ColumnSpec[]} specs
 * @param {number} stride  bytes from one record to the next (rows.js: lasStride)
 * @param {string} [reuse]  see allocateColumns: every column is written here
 */
export function recordsToColumns(bytes, count, source, specs, stride, reuse) {
	if (stride % 4 || bytes.byteOffset % 4)
		throw new Error('x3d-pack: internal error: LAS records must be 4-byte aligned');
	const { format, scale, offset } = source;
	const columns = allocateColumns(specs, count, reuse);
	const a = columns.arrays;
	const n = count * stride;
	const u8 = new Uint8Array(bytes.buffer, bytes.byteOffset, n);
	const u16 = new Uint16Array(bytes.buffer, bytes.byteOffset, n >>> 1);
	const i32 = new Int32Array(bytes.buffer, bytes.byteOffset, n >>> 2);
	const w2 = stride >>> 1;
	const w4 = stride >>> 2;
	if (a.position)
		for (let k = 0; k < 3; k++) scaleAxis(i32, a.position, count, w4, k, scale[k], offset[k]);
	const legacy = format < 6;
	const copy8 = (column, at, mask = 255, shift = 0) => {
		if (column) bytesOf(u8, column, count, stride, at, mask, shift);
	};
	const copy16 = (column, at) => {
		if (column) wordsOf(u16, viewAs(column, Uint16Array), count, w2, at >>> 1, 1);
	};
	copy16(a['a:intensity'], 12);
	if (legacy) {
		copy8(a['a:returnNumber'], 14, 7);
		copy8(a['a:numberOfReturns'], 14, 7, 3);
		copy8(a['a:classification'], 15, 31);
		copy8(a['a:scanAngleRank'], 16); // Int8: the byte as it is
		copy8(a['a:userData'], 17);
		copy16(a['a:pointSourceId'], 18);
	} else {
		copy8(a['a:returnNumber'], 14, 15);
		copy8(a['a:numberOfReturns'], 14, 15, 4);
		copy8(a['a:classification'], 16);
		copy8(a['a:userData'], 17);
		copy16(a['a:scanAngle'], 18); // Int16: the bits as they are
		copy16(a['a:pointSourceId'], 20);
	}
	const gpsTime = a['a:gpsTime'];
	if (gpsTime) wordsOf(u16, viewAs(gpsTime, Uint16Array), count, w2, (legacy ? 20 : 22) >>> 1, 4);
	const colorAt = COLOR_AT[format];
	if (a.color && colorAt !== undefined) wordsOf(u16, a.color, count, w2, colorAt >>> 1, 3);
	copy16(a['a:nir'], 36);
	const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
	const extraAt = STANDARD_LENGTH[format];
	for (const field of source.extraBytes) {
		const out = a[`a:${field.attribute}`];
		if (!out) continue;
		const c = field.components;
		const size = field.bytes / c;
		const read = READERS[field.type];
		for (let i = 0, at = extraAt + field.at; i < count; i++, at += stride)
			for (let k = 0; k < c; k++) {
				const raw = read(view, at + k * size);
				out[i * c + k] = field.scaled ? raw * field.scale[k] + field.offset[k] : raw;
			}
	}
	return columns;
}

// recordsToColumns' loops, each in a function of its own (V8 compiles small functions' loops far better).

const viewAs = (array, Type) =>
	new Type(array.buffer, array.byteOffset, array.byteLength / Type.BYTES_PER_ELEMENT);

/** position[i·3 + k] = X · scale + offset, X the record's Int32 word k. */
function scaleAxis(i32, position, count, words, k, scale, offset) {
	for (let i = 0, w = k; i < count; i++, w += words) position[i * 3 + k] = i32[w] * scale + offset;
}

/** column[i] = (byte `at` of record i >> shift) & mask, stored as the column's type stores the byte (Int8: as is). */
function bytesOf(u8, column, count, stride, at, mask, shift) {
	const out = viewAs(column, Uint8Array);
	for (let i = 0, b = at; i < count; i++, b += stride) out[i] = (u8[b] >> shift) & mask;
}

/** c 16-bit words from word `at` of each record (`step` words apart) to out[i·c …]. */
function wordsOf(u16, out, count, step, at, c) {
	if (c === 1) for (let i = 0, w = at; i < count; i++, w += step) out[i] = u16[w];
	else
		for (let i = 0, w = at; i < count; i++, w += step)
			for (let k = 0; k < c; k++) out[i * c + k] = u16[w + k];
}

const READERS = {
	Uint8: (v, at) => v.getUint8(at),
	Int8: (v, at) => v.getInt8(at),
	Uint16: (v, at) => v.getUint16(at, true),
	Int16: (v, at) => v.getInt16(at, true),
	Uint32: (v, at) => v.getUint32(at, true),
	Int32: (v, at) => v.getInt32(at, true),
	Uint64: (v, at) => Number(v.getBigUint64(at, true)),
	Int64: (v, at) => Number(v.getBigInt64(at, true)),
	Float32: (v, at) => v.getFloat32(at, true),
	Float64: (v, at) => v.getFloat64(at, true),
};
