// LAS point records (raw bytes, as LAS stores them or laz-perf decodes them)
// to columns. Runs in workers.
import { allocateColumns } from '../columns.js';
import { STANDARD_LENGTH } from './las.js';

/**
 * @param {Uint8Array} bytes  `count` records of `source.recordLength` bytes
 * @param {number} count
 * @param {object} source  from openLAS: format, recordLength, scale, offset, extraBytes
 * @param {import('../columns.js').ColumnSpec[]} specs
 */
export function recordsToColumns(bytes, count, source, specs) {
	const { format, recordLength: L, scale, offset } = source;
	const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
	const columns = allocateColumns(specs, count);
	const a = columns.arrays;
	const position = a.position;
	const [sx, sy, sz] = scale;
	const [ox, oy, oz] = offset;
	for (let i = 0, at = 0; i < count; i++, at += L) {
		position[i * 3] = view.getInt32(at, true) * sx + ox;
		position[i * 3 + 1] = view.getInt32(at + 4, true) * sy + oy;
		position[i * 3 + 2] = view.getInt32(at + 8, true) * sz + oz;
	}
	const legacy = format < 6;
	const intensity = a['a:intensity'];
	const classification = a['a:classification'];
	const returnNumber = a['a:returnNumber'];
	const numberOfReturns = a['a:numberOfReturns'];
	const userData = a['a:userData'];
	const pointSourceId = a['a:pointSourceId'];
	const gpsTime = a['a:gpsTime'];
	const scanAngle = legacy ? a['a:scanAngleRank'] : a['a:scanAngle'];
	const nir = a['a:nir'];
	for (let i = 0, at = 0; i < count; i++, at += L) {
		if (intensity) intensity[i] = view.getUint16(at + 12, true);
		const returns = bytes[at + 14];
		if (legacy) {
			if (returnNumber) returnNumber[i] = returns & 7;
			if (numberOfReturns) numberOfReturns[i] = (returns >> 3) & 7;
			if (classification) classification[i] = bytes[at + 15] & 31;
			if (scanAngle) scanAngle[i] = view.getInt8(at + 16);
			if (userData) userData[i] = bytes[at + 17];
			if (pointSourceId) pointSourceId[i] = view.getUint16(at + 18, true);
		} else {
			if (returnNumber) returnNumber[i] = returns & 15;
			if (numberOfReturns) numberOfReturns[i] = returns >> 4;
			if (classification) classification[i] = bytes[at + 16];
			if (userData) userData[i] = bytes[at + 17];
			if (scanAngle) scanAngle[i] = view.getInt16(at + 18, true);
			if (pointSourceId) pointSourceId[i] = view.getUint16(at + 20, true);
		}
	}
	const gpsAt = legacy ? 20 : 22;
	if (gpsTime)
		for (let i = 0, at = gpsAt; i < count; i++, at += L) gpsTime[i] = view.getFloat64(at, true);
	const colorAt = { 2: 20, 3: 28, 5: 28, 7: 30, 8: 30, 10: 30 }[format];
	const color = a.color;
	if (color && colorAt !== undefined)
		for (let i = 0, at = colorAt; i < count; i++, at += L) {
			color[i * 3] = view.getUint16(at, true);
			color[i * 3 + 1] = view.getUint16(at + 2, true);
			color[i * 3 + 2] = view.getUint16(at + 4, true);
		}
	if (nir) for (let i = 0, at = 36; i < count; i++, at += L) nir[i] = view.getUint16(at, true);
	const extraAt = STANDARD_LENGTH[format];
	for (const field of source.extraBytes) {
		const out = a[`a:${field.attribute}`];
		if (!out) continue;
		const c = field.components;
		const size = field.bytes / c;
		const read = READERS[field.type];
		for (let i = 0, at = extraAt + field.at; i < count; i++, at += L)
			for (let k = 0; k < c; k++) {
				const raw = read(view, at + k * size);
				out[i * c + k] = field.scaled ? raw * field.scale[k] + field.offset[k] : raw;
			}
	}
	return columns;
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
