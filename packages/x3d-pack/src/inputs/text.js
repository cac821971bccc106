// XYZ, CSV and TXT point clouds: one point per line, columns separated by
// commas, semicolons, tabs or spaces. What each column is comes from
// `columns` (x y z r g b intensity …, '-' to skip, `name:Type` for a type),
// else from a header line, else from the column count (3: x y z, 4: x y z
// intensity, 6: x y z r g b, 7: x y z intensity r g b as in PTS).
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { basename } from 'node:path';
import { allocateColumns, ARRAY_TYPES } from '../columns.js';
import { InputError } from './errors.js';

const CHUNK_LINES = 500_000;
const ALIASES = {
	x: 'x',
	y: 'y',
	z: 'z',
	'//x': 'x',
	r: 'r',
	red: 'r',
	g: 'g',
	green: 'g',
	b: 'b',
	blue: 'b',
	nx: 'nx',
	ny: 'ny',
	nz: 'nz',
	i: 'intensity',
	intensity: 'intensity',
	classification: 'classification',
};
const DEFAULTS = {
	3: ['x', 'y', 'z'],
	4: ['x', 'y', 'z', 'intensity'],
	6: ['x', 'y', 'z', 'r', 'g', 'b'],
	7: ['x', 'y', 'z', 'intensity', 'r', 'g', 'b'],
};
const isComment = (line) =>
	line.startsWith('#') || (line.startsWith('//') && !/^\/\/\s*x\b/i.test(line));

/**
 * @param {string} path
 * @param {{ columns?: string[], delimiter?: string, skipLines?: number }} options
 */
export function openText(path, { columns, delimiter, skipLines = 0 } = {}) {
	const file = basename(path);
	const fd = openSync(path, 'r');
	try {
		const size = fstatSync(fd).size;
		const head = Buffer.alloc(Math.min(size, 1 << 16));
		readSync(fd, head, 0, head.length, 0);
		const lines = head.toString('latin1').split('\n');
		if (size > head.length) lines.pop(); // maybe cut
		let firstData = skipLines;
		while (
			firstData < lines.length &&
			(lines[firstData].trim() === '' || isComment(lines[firstData].trim()))
		)
			firstData++;
		if (firstData >= lines.length)
			throw new InputError(file, 'no points (no data line)', { line: firstData + 1 });
		const sample = lines[firstData].trim();
		const separator = delimiter
			? new RegExp(`\\s*${delimiter.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}\\s*`)
			: sample.includes(',')
				? /\s*,\s*/
				: sample.includes(';')
					? /\s*;\s*/
					: sample.includes('\t')
						? /\s*\t\s*/
						: /\s+/;
		const words = sample.replace(/^\/\/\s*/, '//').split(separator);
		// A header line: names where numbers should be (with a mapping given: in the x column).
		const numeric = (w) => w !== '' && Number.isFinite(Number(w));
		const xColumn =
			columns?.findIndex((c) => ALIASES[String(c).split(':')[0].toLowerCase()] === 'x') ?? -1;
		const header = columns ? xColumn >= 0 && !numeric(words[xColumn]) : !words.every(numeric);
		let names = columns;
		if (!names && header) names = words.map((w) => w.replace(/^"|"$/g, ''));
		if (!names) {
			names = DEFAULTS[words.length];
			if (!names) names = ['x', 'y', 'z', ...words.slice(3).map((_, i) => `column${i + 4}`)];
		}
		if (header) firstData++;
		const mapping = names.map((raw, index) => {
			const [name, typeName] = String(raw).split(':');
			const canonical = ALIASES[name.toLowerCase()] ?? (name === '-' ? '-' : name);
			if (typeName && !ARRAY_TYPES[typeName])
				throw new InputError(
					file,
					`column ${index + 1} ('${raw}'): unknown type ${typeName} (one of ${Object.keys(ARRAY_TYPES).join(', ')})`,
				);
			return { index, name: canonical, type: typeName };
		});
		const role = (n) => mapping.find((m) => m.name === n);
		for (const axis of ['x', 'y', 'z'])
			if (!role(axis))
				throw new InputError(
					file,
					`no ${axis} column (the columns are ${names.join(' ')}); name them with columns`,
					{ line: firstData + 1 },
				);
		const hasColor = ['r', 'g', 'b'].every(role);
		const hasNormal = ['nx', 'ny', 'nz'].every(role);
		const fields = mapping.map((m) => {
			const f = { index: m.index, name: m.name };
			if (m.name === '-') f.skip = true;
			else if ('xyz'.includes(m.name) && m.name.length === 1) f.position = 'xyz'.indexOf(m.name);
			else if (['r', 'g', 'b'].includes(m.name) && hasColor) f.color = 'rgb'.indexOf(m.name);
			else if (['nx', 'ny', 'nz'].includes(m.name) && hasNormal)
				f.normal = ['nx', 'ny', 'nz'].indexOf(m.name);
			else {
				f.attribute = m.name;
				f.type = m.type ?? (m.name === 'classification' ? 'Uint8' : 'Float32');
			}
			return f;
		});
		// Chunks of whole lines, found by one pass over the file's newlines.
		const chunks = [];
		let line = 0;
		let chunkStart = 0;
		let chunkLine = 1;
		const buffer = Buffer.alloc(1 << 20);
		for (let at = 0; at < size;) {
			const got = readSync(fd, buffer, 0, Math.min(buffer.length, size - at), at);
			for (let i = buffer.indexOf(10, 0); i >= 0 && i < got; i = buffer.indexOf(10, i + 1)) {
				line++;
				if (line - chunkLine + 1 >= CHUNK_LINES) {
					chunks.push({
						offset: chunkStart,
						bytes: at + i + 1 - chunkStart,
						line: chunkLine,
						lines: line - chunkLine + 1,
					});
					chunkStart = at + i + 1;
					chunkLine = line + 1;
				}
			}
			at += got;
		}
		if (chunkStart < size)
			chunks.push({
				offset: chunkStart,
				bytes: size - chunkStart,
				line: chunkLine,
				lines: line + 1 - chunkLine + 1,
			});
		const source = {
			kind: 'text',
			path,
			file,
			separator: separator.source,
			fields,
			firstData,
			width: mapping.length,
		};
		const estimate = chunks.reduce((n, c) => n + c.lines, 0) - firstData;
		for (const c of chunks) c.count = c.lines; // at most; the decoded count is exact
		return {
			kind: 'text',
			file,
			pointCount: estimate,
			exactCount: false,
			bounds: null,
			resolution: null,
			schema: {
				color: hasColor,
				normal: hasNormal,
				attributes: fields
					.filter((f) => f.attribute)
					.map((f) => ({ name: f.attribute, type: f.type, components: 1 })),
			},
			crs: {},
			notes: [],
			source,
			chunks,
		};
	} finally {
		closeSync(fd);
	}
}

/** Worker side: the data lines of one chunk to columns. */
export function decodeTextChunk(source, chunk, specs, readBytes) {
	const { file, fields, firstData, width } = source;
	const separator = new RegExp(source.separator);
	const text = readBytes(source.path, chunk.offset, chunk.bytes).toString('latin1');
	const columns = allocateColumns(specs, chunk.lines);
	const a = columns.arrays;
	let n = 0;
	let at = 0;
	for (let line = chunk.line; at < text.length; line++) {
		let end = text.indexOf('\n', at);
		if (end < 0) end = text.length;
		const raw = text.slice(at, end).trim();
		at = end + 1;
		if (line <= firstData || raw === '' || isComment(raw)) continue;
		const words = raw.split(separator);
		if (words.length < width)
			throw new InputError(
				file,
				`${words.length} columns, ${width} expected (${fields.map((f) => f.name).join(' ')})`,
				{ line },
			);
		for (const f of fields) {
			if (f.skip) continue;
			const word = words[f.index];
			const value = Number(word);
			if (word === '' || !Number.isFinite(value))
				throw new InputError(
					file,
					`column ${f.index + 1} (${f.name}) is '${word}', not a finite number`,
					{ line },
				);
			if (f.position !== undefined) a.position[n * 3 + f.position] = value;
			else if (f.color !== undefined) a.color[n * 3 + f.color] = value;
			else if (f.normal !== undefined) a.normal[n * 3 + f.normal] = value;
			else a[`a:${f.attribute}`][n] = value;
		}
		n++;
	}
	return shrink(columns, specs, n);
}

function shrink(columns, specs, n) {
	if (n === columns.count) return columns;
	const arrays = {};
	for (const s of specs) arrays[s.key] = columns.arrays[s.key].slice(0, n * s.components);
	return { count: n, arrays };
}
