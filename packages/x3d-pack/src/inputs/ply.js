// PLY point clouds: ASCII and binary (little or big endian), any numeric
// property types (double positions included, which three's PLYLoader keeps
// as Float64 and WebGL cannot draw), colours, normals, and every other vertex
// property as an attribute.
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { basename } from 'node:path';
import { allocateColumns } from '../columns.js';
import { InputError } from './errors.js';

const TYPES = {
	char: ['Int8', 1],
	int8: ['Int8', 1],
	uchar: ['Uint8', 1],
	uint8: ['Uint8', 1],
	short: ['Int16', 2],
	int16: ['Int16', 2],
	ushort: ['Uint16', 2],
	uint16: ['Uint16', 2],
	int: ['Int32', 4],
	int32: ['Int32', 4],
	uint: ['Uint32', 4],
	uint32: ['Uint32', 4],
	float: ['Float32', 4],
	float32: ['Float32', 4],
	double: ['Float64', 8],
	float64: ['Float64', 8],
};
const COLOR_NAMES = {
	red: 0,
	green: 1,
	blue: 2,
	r: 0,
	g: 1,
	b: 2,
	diffuse_red: 0,
	diffuse_green: 1,
	diffuse_blue: 2,
};
const NORMAL_NAMES = { nx: 0, ny: 1, nz: 2, normal_x: 0, normal_y: 1, normal_z: 2 };
const SKIPPED = new Set(['alpha', 'a', 'diffuse_alpha']);
const CHUNK = 1_000_000;

export function openPLY(path) {
	const file = basename(path);
	const fd = openSync(path, 'r');
	try {
		const size = fstatSync(fd).size;
		const head = Buffer.alloc(Math.min(size, 1 << 16));
		readSync(fd, head, 0, head.length, 0);
		const end = head.indexOf('end_header');
		if (head.toString('latin1', 0, 3) !== 'ply')
			throw new InputError(file, 'not a PLY file (no "ply" first line)', { line: 1 });
		if (end < 0) throw new InputError(file, 'no end_header in the first 64 KiB', { byte: 0 });
		let dataStart = end + 'end_header'.length;
		if (head[dataStart] === 13) dataStart++;
		if (head[dataStart] === 10) dataStart++;
		const lines = head.toString('latin1', 0, end).split(/\r?\n/);
		let format = null;
		const elements = [];
		lines.forEach((raw, i) => {
			const words = raw.trim().split(/\s+/);
			const where = { line: i + 1 };
			if (words[0] === 'format') {
				format = words[1];
				if (!['ascii', 'binary_little_endian', 'binary_big_endian'].includes(format))
					throw new InputError(file, `unknown PLY format '${format}'`, where);
			} else if (words[0] === 'element') {
				const count = Number(words[2]);
				if (!Number.isInteger(count) || count < 0)
					throw new InputError(file, `element ${words[1]} has the count '${words[2]}'`, where);
				elements.push({ name: words[1], count, properties: [], line: i + 1 });
			} else if (words[0] === 'property') {
				const element = elements.at(-1);
				if (!element) throw new InputError(file, 'a property before any element', where);
				if (words[1] === 'list') {
					element.properties.push({
						name: words[4],
						list: true,
						countType: TYPES[words[2]],
						type: TYPES[words[3]],
					});
					return;
				}
				const type = TYPES[words[1]];
				if (!type) throw new InputError(file, `unknown property type '${words[1]}'`, where);
				element.properties.push({ name: words[2], type });
			}
		});
		if (!format) throw new InputError(file, 'no format line in the header', { line: 2 });
		const vertexIndex = elements.findIndex((e) => e.name === 'vertex');
		if (vertexIndex < 0) throw new InputError(file, 'no vertex element', { line: 1 });
		const vertex = elements[vertexIndex];
		if (vertex.count === 0)
			throw new InputError(file, 'the file holds no points (element vertex 0)', {
				line: vertex.line,
			});
		if (vertex.properties.some((p) => p.list))
			throw new InputError(file, 'list properties in the vertex element are not read', {
				line: vertex.line,
			});
		const byName = new Map(vertex.properties.map((p, i) => [p.name, i]));
		for (const axis of ['x', 'y', 'z'])
			if (!byName.has(axis))
				throw new InputError(file, `the vertex element has no property ${axis}`, {
					line: vertex.line,
				});
		// Where each property goes: position, colour, normal or an attribute.
		let offset = 0;
		const fields = vertex.properties.map((p) => {
			const field = { name: p.name, type: p.type[0], bytes: p.type[1], offset };
			offset += p.type[1];
			if (p.name === 'x' || p.name === 'y' || p.name === 'z')
				field.position = 'xyz'.indexOf(p.name);
			else if (p.name in COLOR_NAMES) field.color = COLOR_NAMES[p.name];
			else if (p.name in NORMAL_NAMES) field.normal = NORMAL_NAMES[p.name];
			else if (SKIPPED.has(p.name)) field.skip = true;
			else field.attribute = p.name;
			return field;
		});
		const hasColor = [0, 1, 2].every((k) => fields.some((f) => f.color === k));
		const hasNormal = [0, 1, 2].every((k) => fields.some((f) => f.normal === k));
		for (const f of fields) {
			if (f.color !== undefined && !hasColor) f.skip = true;
			if (f.normal !== undefined && !hasNormal) f.skip = true;
		}
		const recordLength = offset;
		const source = { kind: 'ply', path, file, format, fields, recordLength };
		const chunks = [];
		if (format === 'ascii') {
			// Lines of the elements before the vertices, then one line per vertex.
			let skip = elements.slice(0, vertexIndex).reduce((n, e) => n + e.count, 0);
			const headerLines = lines.length;
			let found = 0;
			let end = size;
			scanLines(fd, size, dataStart, (lineStart, lineNumber) => {
				if (skip > 0) {
					skip--;
					return true;
				}
				if (found === vertex.count) {
					end = lineStart;
					return false;
				}
				if (found % CHUNK === 0)
					chunks.push({
						offset: lineStart,
						count: Math.min(CHUNK, vertex.count - found),
						first: found,
						line: headerLines + lineNumber,
					});
				found++;
				return true;
			});
			if (found < vertex.count)
				throw new InputError(
					file,
					`the header says ${vertex.count} vertices, the file ends after ${found} vertex lines`,
					{
						line: headerLines + found + 1,
					},
				);
			for (let i = 0; i < chunks.length; i++)
				chunks[i].bytes = (chunks[i + 1]?.offset ?? end) - chunks[i].offset;
		} else {
			let at = dataStart;
			for (const e of elements.slice(0, vertexIndex)) {
				if (e.properties.some((p) => p.list))
					throw new InputError(
						file,
						`binary element '${e.name}' with list properties before the vertices is not read`,
						{ line: e.line },
					);
				at += e.count * e.properties.reduce((n, p) => n + p.type[1], 0);
			}
			const needed = at + vertex.count * recordLength;
			if (needed > size)
				throw new InputError(
					file,
					`the header says ${vertex.count} vertices of ${recordLength} bytes from byte ${at}, which needs ${needed} bytes; the file has ${size} (truncated, or the header is wrong)`,
					{ byte: size },
				);
			for (let first = 0; first < vertex.count; first += CHUNK) {
				const count = Math.min(CHUNK, vertex.count - first);
				chunks.push({
					offset: at + first * recordLength,
					bytes: count * recordLength,
					count,
					first,
				});
			}
		}
		const attributes = fields
			.filter((f) => f.attribute && !f.skip)
			.map((f) => ({ name: f.attribute, type: f.type, components: 1 }));
		return {
			kind: 'ply',
			file,
			pointCount: vertex.count,
			bounds: null,
			resolution: null,
			schema: { color: hasColor, normal: hasNormal, attributes },
			crs: {},
			notes: [],
			source,
			chunks,
		};
	} finally {
		closeSync(fd);
	}
}

/** Calls `onLine(byteOffset, lineNumber)` (1-based, from `start`) for each line start until it returns false. */
function scanLines(fd, size, start, onLine) {
	const buffer = Buffer.alloc(1 << 20);
	let lineNumber = 1;
	if (start < size && !onLine(start, lineNumber)) return;
	for (let at = start; at < size;) {
		const got = readSync(fd, buffer, 0, Math.min(buffer.length, size - at), at);
		let i = buffer.indexOf(10, 0);
		while (i >= 0 && i < got) {
			const lineStart = at + i + 1;
			lineNumber++;
			if (lineStart < size && !onLine(lineStart, lineNumber)) return;
			i = buffer.indexOf(10, i + 1);
		}
		at += got;
	}
}

const GETTERS = {
	Int8: (v, at) => v.getInt8(at),
	Uint8: (v, at) => v.getUint8(at),
	Int16: (v, at, le) => v.getInt16(at, le),
	Uint16: (v, at, le) => v.getUint16(at, le),
	Int32: (v, at, le) => v.getInt32(at, le),
	Uint32: (v, at, le) => v.getUint32(at, le),
	Float32: (v, at, le) => v.getFloat32(at, le),
	Float64: (v, at, le) => v.getFloat64(at, le),
};

/** A colour value as a 0–255 or 0–65535 integer (floats are 0–1). */
const colorValue = (value, type) =>
	type === 'Float32' || type === 'Float64'
		? Math.round(Math.min(1, Math.max(0, value)) * 255)
		: value;

/** Worker side: one chunk of vertices to columns. */
export function decodePLYChunk(source, chunk, specs, readBytes) {
	const { fields, recordLength, file } = source;
	const bytes = readBytes(source.path, chunk.offset, chunk.bytes);
	const columns = allocateColumns(specs, chunk.count);
	const a = columns.arrays;
	const set = (f, i, value) => {
		if (f.skip) return;
		if (f.position !== undefined) a.position[i * 3 + f.position] = value;
		else if (f.color !== undefined) a.color[i * 3 + f.color] = colorValue(value, f.type);
		else if (f.normal !== undefined) a.normal[i * 3 + f.normal] = value;
		else a[`a:${f.attribute}`][i] = value;
	};
	if (source.format !== 'ascii') {
		const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
		const le = source.format === 'binary_little_endian';
		for (const f of fields) {
			if (f.skip) continue;
			const get = GETTERS[f.type];
			for (let i = 0, at = f.offset; i < chunk.count; i++, at += recordLength)
				set(f, i, get(view, at, le));
		}
		return columns;
	}
	const text = bytes.toString('latin1');
	let at = 0;
	for (let i = 0; i < chunk.count;) {
		let end = text.indexOf('\n', at);
		if (end < 0) end = text.length;
		const line = text.slice(at, end).trim();
		at = end + 1;
		if (line === '') {
			if (at > text.length)
				throw new InputError(file, `the file ends after ${chunk.first + i} of the vertices`, {
					line: chunk.line + i,
				});
			continue;
		}
		const words = line.split(/\s+/);
		if (words.length < fields.length)
			throw new InputError(
				file,
				`a vertex line has ${words.length} values, the header declares ${fields.length} properties`,
				{ line: chunk.line + i },
			);
		for (let k = 0; k < fields.length; k++) {
			const value = Number(words[k]);
			if (!Number.isFinite(value))
				throw new InputError(
					file,
					`property ${fields[k].name} is '${words[k]}', not a finite number`,
					{ line: chunk.line + i },
				);
			set(fields[k], i, value);
		}
		i++;
	}
	return columns;
}
