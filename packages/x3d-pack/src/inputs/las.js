// LAS and LAZ 1.0–1.4 (and COPC, which is LAZ 1.4): the header, VLRs and
// EVLRs are read here, from the bytes, because copc.js reads only LAS 1.2
// and 1.4 and only the first Extra Bytes VLR (files with several exist); the
// point records are decoded by laz-perf (LAZ) or read as they are (LAS), in
// workers, chunk by chunk (see ./records.js).
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { basename } from 'node:path';
import { decodeChunkTable } from './laz-chunks.js';
import { InputError } from './errors.js';

/** Bytes of the standard part of each point data record format (LAS 1.4 R15, Table 7–17). */
export const STANDARD_LENGTH = [20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67];
const COLOR_FORMATS = new Set([2, 3, 5, 7, 8, 10]);
const GPS_FORMATS = new Set([1, 3, 4, 5, 6, 7, 8, 9, 10]);
const WAVE_FORMATS = new Set([4, 5, 9, 10]);
/** laz-perf 0.0.7 decodes these (waveform formats crash it). */
const LAZ_FORMATS = new Set([0, 1, 2, 3, 6, 7, 8]);
const U32_MAX = 0xffffffff;

/** Extra Bytes data types 1–10 (LAS 1.4 Table 24) as BinaryGeometry types. */
const EB_TYPES = [
	null,
	['Uint8', 1],
	['Int8', 1],
	['Uint16', 2],
	['Int16', 2],
	['Uint32', 4],
	['Int32', 4],
	['Uint64', 8],
	['Int64', 8],
	['Float32', 4],
	['Float64', 8],
];

function readAt(fd, position, length) {
	const bytes = Buffer.alloc(length);
	const got = readSync(fd, bytes, 0, length, position);
	return got === length ? bytes : bytes.subarray(0, got);
}

const cString = (bytes) => {
	const end = bytes.indexOf(0);
	return bytes.toString('latin1', 0, end < 0 ? bytes.length : end).trim();
};

/**
 * Reads everything but the points: header, VLRs, EVLRs, Extra Bytes fields,
 * CRS, and the chunks the points are decoded in.
 * @param {string} path
 * @param {{ chunkPoints?: number }} [options]
 */
export async function openLAS(path, { chunkPoints = 500_000 } = {}) {
	const file = basename(path);
	const fd = openSync(path, 'r');
	try {
		const fileSize = fstatSync(fd).size;
		const fail = (message, byte) => {
			throw new InputError(file, message, { byte });
		};
		if (fileSize < 227) fail(`${fileSize} bytes is shorter than a LAS header (227 bytes)`, 0);
		const head = readAt(fd, 0, Math.min(fileSize, 375));
		if (head.toString('latin1', 0, 4) !== 'LASF') fail('not a LAS file (no LASF signature)', 0);
		const major = head[24];
		const minor = head[25];
		if (major !== 1 || minor > 4) fail(`LAS version ${major}.${minor} is not 1.0–1.4`, 24);
		const headerSize = head.readUInt16LE(94);
		const pointDataOffset = head.readUInt32LE(96);
		const vlrCount = head.readUInt32LE(100);
		const formatByte = head[104];
		const format = formatByte & 0x3f;
		const compressed = (formatByte & 0xc0) !== 0;
		const recordLength = head.readUInt16LE(105);
		let pointCount = head.readUInt32LE(107);
		const scale = [head.readDoubleLE(131), head.readDoubleLE(139), head.readDoubleLE(147)];
		const offset = [head.readDoubleLE(155), head.readDoubleLE(163), head.readDoubleLE(171)];
		const max = [head.readDoubleLE(179), head.readDoubleLE(195), head.readDoubleLE(211)];
		const min = [head.readDoubleLE(187), head.readDoubleLE(203), head.readDoubleLE(219)];
		let evlrOffset = 0;
		let evlrCount = 0;
		if (minor >= 4 && headerSize >= 375) {
			evlrOffset = Number(head.readBigUInt64LE(235));
			evlrCount = head.readUInt32LE(243);
			const count64 = Number(head.readBigUInt64LE(247));
			if (pointCount === 0 || count64 > pointCount) pointCount = count64;
		}
		if (format >= STANDARD_LENGTH.length)
			fail(`unknown point data record format ${format} (LAS has 0–10)`, 104);
		if (recordLength < STANDARD_LENGTH[format])
			fail(
				`point format ${format} records are at least ${STANDARD_LENGTH[format]} bytes, the header says ${recordLength}`,
				105,
			);
		if (scale.some((s) => !(s > 0) || !Number.isFinite(s)))
			fail(`scale ${scale.join(' ')} is not positive`, 131);
		if (pointDataOffset > fileSize)
			fail(
				`point data offset ${pointDataOffset} lies beyond the end of the file (${fileSize} bytes)`,
				96,
			);
		if (pointCount === 0) fail('the file holds no points (point count 0)', 107);

		const vlrs = readVLRs(fd, file, headerSize, vlrCount, pointDataOffset, false);
		if (evlrCount > 0 && evlrOffset > 0) {
			if (evlrOffset >= fileSize)
				fail(
					`the EVLRs at byte ${evlrOffset} lie beyond the end of the file (${fileSize} bytes)`,
					235,
				);
			vlrs.push(...readVLRs(fd, file, evlrOffset, evlrCount, fileSize, true));
		}

		const notes = [];
		const extraBytes = extraBytesFields(vlrs, recordLength - STANDARD_LENGTH[format], notes, file);
		const crs = crsOf(vlrs);
		if (WAVE_FORMATS.has(format))
			notes.push(
				`point format ${format} has waveform packets: the points are read, the waveforms ignored`,
			);

		const boundsOK =
			min.every(Number.isFinite) && max.every(Number.isFinite) && min.every((m, k) => m <= max[k]);
		const source = {
			kind: 'las',
			path,
			file,
			pointCount,
			// LAZ decoded past its real end (a point count that lies) yields points that drift far out of these.
			bounds: boundsOK ? { min, max } : null,
			format,
			recordLength,
			scale,
			offset,
			compressed,
			extraBytes,
		};
		const copc = vlrs.find((v) => v.userId === 'copc' && v.recordId === 1);
		let chunks;
		if (compressed) {
			if (!LAZ_FORMATS.has(format))
				fail(
					`LAZ point format ${format} is not decoded (laz-perf reads LAZ formats 0–3 and 6–8; decompress it to LAS first, e.g. with laszip or laspy)`,
					104,
				);
			chunks = copc
				? await copcChunks(path, file, pointCount)
				: lazChunks(fd, file, vlrs, pointDataOffset, pointCount, fileSize);
		} else {
			const end = pointDataOffset + pointCount * recordLength;
			if (end > fileSize)
				fail(
					`the header says ${pointCount} points of ${recordLength} bytes from byte ${pointDataOffset}, which needs ${end} bytes; the file has ${fileSize} (truncated, or the point count is wrong)`,
					107,
				);
			chunks = [];
			for (let start = 0; start < pointCount; start += chunkPoints) {
				const count = Math.min(chunkPoints, pointCount - start);
				chunks.push({
					offset: pointDataOffset + start * recordLength,
					bytes: count * recordLength,
					count,
					first: start,
				});
			}
		}
		const resolution = Math.min(...scale);
		return {
			kind: copc ? 'copc' : compressed ? 'laz' : 'las',
			file,
			version: `${major}.${minor}`,
			format,
			pointCount,
			bounds:
				min.every(Number.isFinite) && max.every(Number.isFinite) && min.every((m, k) => m <= max[k])
					? { min, max }
					: null,
			resolution,
			schema: lasSchema(format, extraBytes),
			crs,
			notes,
			source,
			chunks,
		};
	} finally {
		closeSync(fd);
	}
}

function readVLRs(fd, file, start, count, limit, extended) {
	const headLength = extended ? 60 : 54;
	const vlrs = [];
	let at = start;
	for (let i = 0; i < count; i++) {
		if (at + headLength > limit)
			throw new InputError(
				file,
				`${extended ? 'EVLR' : 'VLR'} ${i + 1} of ${count} does not fit before byte ${limit}`,
				{ byte: at },
			);
		const head = readAt(fd, at, headLength);
		const userId = cString(head.subarray(2, 18));
		const recordId = head.readUInt16LE(18);
		const length = extended ? Number(head.readBigUInt64LE(20)) : head.readUInt16LE(20);
		const description = cString(head.subarray(extended ? 28 : 22, extended ? 60 : 54));
		const contentAt = at + headLength;
		if (contentAt + length > limit)
			throw new InputError(
				file,
				`${extended ? 'EVLR' : 'VLR'} ${i + 1} (${userId} ${recordId}) of ${length} bytes runs past byte ${limit}`,
				{ byte: at },
			);
		// Only the records read here are kept in memory (a COPC hierarchy EVLR can be large).
		const wanted =
			userId === 'LASF_Spec' ||
			userId === 'LASF_Projection' ||
			userId === 'laszip encoded' ||
			userId === 'copc';
		vlrs.push({
			userId,
			recordId,
			description,
			at,
			contentAt,
			length,
			data: wanted && length < 64 << 20 ? readAt(fd, contentAt, length) : null,
		});
		at = contentAt + length;
	}
	return vlrs;
}

/** Every Extra Bytes descriptor of every Extra Bytes VLR/EVLR, in file order, with its byte offset in the record's extra part. */
function extraBytesFields(vlrs, extraLength, notes, file) {
	const fields = [];
	let at = 0;
	for (const vlr of vlrs) {
		if (vlr.userId !== 'LASF_Spec' || vlr.recordId !== 4 || !vlr.data) continue;
		for (let d = 0; d + 192 <= vlr.data.length; d += 192) {
			const b = vlr.data.subarray(d, d + 192);
			const dataType = b[2];
			const options = b[3];
			const name = cString(b.subarray(4, 36)) || `extra${fields.length}`;
			let type;
			let components;
			let bytes;
			if (dataType === 0) {
				// Undocumented bytes: options holds their count.
				bytes = options;
				type = 'Uint8';
				components = options;
			} else if (dataType <= 30) {
				components = Math.floor((dataType - 1) / 10) + 1;
				const base = EB_TYPES[((dataType - 1) % 10) + 1];
				type = base[0];
				bytes = base[1] * components;
			} else {
				notes.push(
					`Extra Bytes field '${name}' has the unknown data type ${dataType}: its bytes are skipped`,
				);
				at += options || 0;
				continue;
			}
			const scaled = (options & 8) !== 0 || (options & 16) !== 0;
			const scale = [0, 1, 2].map((k) => ((options & 8) !== 0 ? b.readDoubleLE(112 + 8 * k) : 1));
			const offset = [0, 1, 2].map((k) => ((options & 16) !== 0 ? b.readDoubleLE(136 + 8 * k) : 0));
			if (at + bytes > extraLength) {
				throw new InputError(
					file,
					`Extra Bytes field '${name}' (${bytes} bytes at ${at}) does not fit in the ${extraLength} extra bytes of each point record`,
					{ byte: vlr.contentAt + d },
				);
			}
			if (dataType === 0 && (components < 1 || components > 4)) {
				if (bytes > 0)
					notes.push(`undocumented Extra Bytes '${name}' (${bytes} bytes) are skipped`);
				at += bytes;
				continue;
			}
			fields.push({ name, dataType, type, components, at, bytes, scaled, scale, offset });
			at += bytes;
		}
	}
	if (at < extraLength)
		notes.push(
			`${extraLength - at} extra bytes per point have no Extra Bytes descriptor and are skipped`,
		);
	return fields;
}

function crsOf(vlrs) {
	const crs = {};
	for (const vlr of vlrs) {
		if (!vlr.data) continue;
		const isProjection = vlr.userId === 'LASF_Projection';
		if (isProjection && vlr.recordId === 2112 && crs.wkt === undefined) crs.wkt = cString(vlr.data);
		else if (isProjection && vlr.recordId === 34735) {
			crs.geoKeys = [];
			for (let i = 0; i + 2 <= vlr.data.length; i += 2) crs.geoKeys.push(vlr.data.readUInt16LE(i));
		} else if (isProjection && vlr.recordId === 34736) {
			crs.geoDoubleParams = [];
			for (let i = 0; i + 8 <= vlr.data.length; i += 8)
				crs.geoDoubleParams.push(vlr.data.readDoubleLE(i));
		} else if (isProjection && vlr.recordId === 34737)
			crs.geoAsciiParams = vlr.data.toString('latin1').replace(/\0+$/, '');
	}
	return crs;
}

/** Attribute schema of a point format: what is kept, with BinaryGeometry type names. */
function lasSchema(format, extraBytes) {
	const legacy = format < 6;
	const attributes = [
		{ name: 'intensity', type: 'Uint16', components: 1 },
		{ name: 'classification', type: 'Uint8', components: 1 },
		{ name: 'returnNumber', type: 'Uint8', components: 1 },
		{ name: 'numberOfReturns', type: 'Uint8', components: 1 },
		legacy
			? { name: 'scanAngleRank', type: 'Int8', components: 1 }
			: { name: 'scanAngle', type: 'Int16', components: 1 },
		{ name: 'userData', type: 'Uint8', components: 1 },
		{ name: 'pointSourceId', type: 'Uint16', components: 1 },
	];
	if (GPS_FORMATS.has(format)) attributes.push({ name: 'gpsTime', type: 'Float64', components: 1 });
	if (format === 8 || format === 10)
		attributes.push({ name: 'nir', type: 'Uint16', components: 1 });
	const names = new Set(attributes.map((a) => a.name));
	for (const field of extraBytes) {
		let name = field.name;
		for (let n = 2; names.has(name); n++) name = `${field.name}_${n}`;
		names.add(name);
		field.attribute = name;
		const type =
			field.scaled || field.type === 'Uint64' || field.type === 'Int64' ? 'Float64' : field.type;
		attributes.push({ name, type, components: field.components, extraBytes: field });
	}
	return { color: COLOR_FORMATS.has(format), normal: false, attributes };
}

/** Chunks of a plain LAZ file, from its chunk table. */
function lazChunks(fd, file, vlrs, pointDataOffset, pointCount, fileSize) {
	const laszip = vlrs.find((v) => v.userId === 'laszip encoded' && v.recordId === 22204);
	if (!laszip?.data || laszip.data.length < 34)
		throw new InputError(file, 'compressed points but no laszip VLR (22204)', { byte: 104 });
	const compressor = laszip.data.readUInt16LE(0);
	const chunkSize = laszip.data.readUInt32LE(12);
	if (compressor !== 2 && compressor !== 3)
		throw new InputError(
			file,
			`LAZ compressor ${compressor} (not chunked) is not read; recompress it with a current laszip`,
			{ byte: laszip.contentAt },
		);
	if (pointDataOffset + 8 > fileSize)
		throw new InputError(file, `the file ends before its point data (byte ${pointDataOffset})`, {
			byte: fileSize,
		});
	let tableAt = Number(readAt(fd, pointDataOffset, 8).readBigInt64LE(0));
	if (tableAt === -1) {
		// Written by a streaming writer: the table's position is in the last 8 bytes.
		tableAt = Number(readAt(fd, fileSize - 8, 8).readBigInt64LE(0));
	}
	if (tableAt < pointDataOffset + 8 || tableAt + 8 > fileSize)
		throw new InputError(
			file,
			`the LAZ chunk table should be at byte ${tableAt}, but the file has ${fileSize} bytes (truncated?)`,
			{ byte: pointDataOffset },
		);
	const tableHead = readAt(fd, tableAt, 8);
	const version = tableHead.readUInt32LE(0);
	const chunkCount = tableHead.readUInt32LE(4);
	if (version !== 0)
		throw new InputError(file, `LAZ chunk table version ${version} is not 0`, { byte: tableAt });
	const variable = chunkSize === U32_MAX;
	const tableBytes = readAt(
		fd,
		tableAt + 8,
		Math.min(fileSize - tableAt - 8, chunkCount * 16 + 4096),
	);
	let table;
	try {
		table = decodeChunkTable(tableBytes, chunkCount, variable);
	} catch (error) {
		throw new InputError(
			file,
			`the LAZ chunk table of ${chunkCount} chunks does not decode: ${error.message}`,
			{
				byte: tableAt,
			},
		);
	}
	const chunks = [];
	let at = pointDataOffset + 8;
	let first = 0;
	for (let i = 0; i < chunkCount; i++) {
		const count = variable ? table.counts[i] : Math.min(chunkSize, pointCount - first);
		const bytes = table.sizes[i];
		if (count <= 0 || bytes <= 0 || at + bytes > tableAt)
			throw new InputError(
				file,
				count <= 0
					? `the header says ${pointCount} points, but the chunk table holds ${chunkCount} chunks of ${chunkSize} (the point count is wrong)`
					: `LAZ chunk ${i + 1} of ${chunkCount} (${bytes} bytes) runs past the chunk table at byte ${tableAt} (the file is damaged)`,
				{ byte: count <= 0 ? 107 : at },
			);
		chunks.push({ offset: at, bytes, count, first });
		at += bytes;
		first += count;
	}
	if (first !== pointCount)
		throw new InputError(
			file,
			`the header says ${pointCount} points, the LAZ chunks hold ${first} (the point count is wrong)`,
			{ byte: 107 },
		);
	return chunks;
}

/** Chunks of a COPC file: one per octree node of its hierarchy (read by copc.js). */
async function copcChunks(path, file, pointCount) {
	const { Copc } = await import('copc');
	const copc = await Copc.create(path);
	const chunks = [];
	const pages = [copc.info.rootHierarchyPage];
	while (pages.length) {
		const page = pages.pop();
		const subtree = await Copc.loadHierarchyPage(path, page);
		for (const node of Object.values(subtree.nodes))
			if (node && node.pointCount > 0)
				chunks.push({
					offset: node.pointDataOffset,
					bytes: node.pointDataLength,
					count: node.pointCount,
				});
		for (const child of Object.values(subtree.pages)) if (child) pages.push(child);
	}
	chunks.sort((a, b) => a.offset - b.offset);
	let first = 0;
	for (const chunk of chunks) {
		chunk.first = first;
		first += chunk.count;
	}
	if (first !== pointCount)
		throw new InputError(
			file,
			`the header says ${pointCount} points, the COPC hierarchy holds ${first}`,
			{ byte: 247 },
		);
	return chunks;
}
