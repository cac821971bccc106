// LAS point records (raw bytes, as LAS stores them or laz-perf decodes them)
// to columns. Runs in workers.
import { allocateColumns } from '../columns.js';
import { STANDARD_LENGTH } from './las.js';

/** Byte offset of the r g b fields in the records of each point format that has them. */
export const COLOR_AT = { 2: 20, 3: 28, 5: 28, 7: 30, 8: 30, 10: 30 };

/**
 * Where each value column (every spec but position) lies in a LAS record. A column the bytes
 * are: `{ key, at, size, mask, shift }`, the `size` bytes (all its components) at byte `at` of
 * the record, or for one byte (byte >> shift) & mask. A column converted from its bytes (scaled
 * Extra Bytes, and 64-bit integers, which become Float64): `{ key, at, field }`, the Extra Bytes
 * field. Columns of the specs that the format does not have are left out. The one description of
 * the records' layout: recordsToColumns reads it in JavaScript, a node's columns are made by it
 * in WebAssembly (kernels.js).
 * @param {object} source  from openLAS: format, extraBytes
 * @param {import('../columns.js').ColumnSpec[]} specs
 */
export function lasFields(source, specs) {
	const { format } = source;
	const legacy = format < 6;
	const place = {
		'a:intensity': [12, 2],
		'a:returnNumber': legacy ? [14, 1, 7] : [14, 1, 15],
		'a:numberOfReturns': legacy ? [14, 1, 7, 3] : [14, 1, 15, 4],
		'a:classification': legacy ? [15, 1, 31] : [16, 1],
		'a:scanAngleRank': [16, 1], // Int8: the byte as it is
		'a:scanAngle': [18, 2], // Int16: the bits as they are
		'a:userData': [17, 1],
		'a:pointSourceId': legacy ? [18, 2] : [20, 2],
		'a:gpsTime': [legacy ? 20 : 22, 8],
		'a:nir': [36, 2],
	};
	if (COLOR_AT[format] !== undefined) place.color = [COLOR_AT[format], 6];
	const extraAt = STANDARD_LENGTH[format];
	const extra = new Map(source.extraBytes.map((f) => [`a:${f.attribute}`, f]));
	const fields = [];
	for (const { key } of specs) {
		const field = extra.get(key);
		if (field) {
			const at = extraAt + field.at;
			const converted = field.scaled || field.type === 'Uint64' || field.type === 'Int64';
			fields.push(
				converted ? { key, at, field } : { key, at, size: field.bytes, mask: 255, shift: 0 },
			);
		} else if (place[key]) {
			const [at, size, mask = 255, shift = 0] = place[key];
			fields.push({ key, at, size, mask, shift });
		}
	}
	return fields;
}

/**
 * @param {Uint8Array} bytes  `count` records, one every `stride` bytes (byte offset and stride
 *   multiples of 4: the fields are read through typed arrays, one loop per field)
 * @param {number} count
 * @param {object} source  from openLAS: format, recordLength, scale, offset, extraBytes
 * @param {import('../columns.js').ColumnSpec[]} specs
 * @param {number} stride  bytes from one record to the next (rows.js: lasStride)
 */
export function recordsToColumns(bytes, count, source, specs, stride) {
	if (stride % 4 || bytes.byteOffset % 4)
		throw new Error('x3d-pack: internal error: LAS records must be 4-byte aligned');
	const { scale, offset } = source;
	const columns = allocateColumns(specs, count);
	const a = columns.arrays;
	const n = count * stride;
	const u8 = new Uint8Array(bytes.buffer, bytes.byteOffset, n);
	const u16 = new Uint16Array(bytes.buffer, bytes.byteOffset, n >>> 1);
	const i32 = new Int32Array(bytes.buffer, bytes.byteOffset, n >>> 2);
	if (a.position)
		for (let k = 0; k < 3; k++)
			scaleAxis(i32, a.position, count, stride >>> 2, k, scale[k], offset[k]);
	for (const f of lasFields(source, specs)) {
		const out = a[f.key];
		if (f.field) convertField(bytes, out, count, stride, f.at, f.field);
		else if (f.size === 1) bytesOf(u8, out, count, stride, f.at, f.mask, f.shift);
		else if (f.at % 2 === 0 && f.size % 2 === 0)
			wordsOf(u16, viewAs(out, Uint16Array), count, stride >>> 1, f.at >>> 1, f.size >>> 1);
		else copyBytes(u8, viewAs(out, Uint8Array), count, stride, f.at, f.size);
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

/** size bytes at byte `at` of each record to out[i·size …] (fields at odd offsets). */
function copyBytes(u8, out, count, stride, at, size) {
	for (let i = 0, b = at; i < count; i++, b += stride)
		for (let k = 0; k < size; k++) out[i * size + k] = u8[b + k];
}

/** An Extra Bytes field as numbers: its values, scaled when the field says so. */
export function convertField(bytes, out, count, stride, at, field) {
	const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
	const c = field.components;
	const size = field.bytes / c;
	const read = READERS[field.type];
	for (let i = 0, b = at; i < count; i++, b += stride)
		for (let k = 0; k < c; k++) {
			const raw = read(view, b + k * size);
			out[i * c + k] = field.scaled ? raw * field.scale[k] + field.offset[k] : raw;
		}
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
