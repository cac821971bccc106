// vertexCount / primType lists: consecutive ranges of the index (or of the
// vertices without one), each drawn with its own primitive, as X3DOM's draw
// loop does. three.js draws lists (Points, LineSegments, Mesh), so the ranges
// are grouped by primitive and strips, fans and loops become index lists.
import { BinaryDataError } from './errors.js';
import { formatCount, PRIM_TYPE_NAMES, primType } from './types.js';

/**
 * @typedef {{ mode: string, primitive: 'points' | 'lines' | 'triangles', start: number, count: number }} Range
 */

/**
 * @param {ArrayLike<number>} vertexCounts  the vertexCount field
 * @param {readonly string[]} primTypes  the primType field
 * @param {number} available  elements to draw from: the index length, or the vertices without an index
 * @param {{ indexed: boolean, what: string, warn: (message: string, field: string) => void }} options
 *   `what` names the source of `available` in messages ("index 'i.bin'", "coord 'c.bin'")
 * @returns {{ ranges: Range[], total: number }}
 */
export function splitRanges(vertexCounts, primTypes, available, { indexed, what, warn }) {
	let counts = Array.from(vertexCounts);
	if (counts.length === 0 || (counts.length === 1 && counts[0] === 0)) {
		// X3DOM: with an index, vertexCount 0 means the whole index. Without one X3DOM
		// draws nothing; drawing every vertex is more useful, and said.
		if (!indexed && available > 0)
			warn(
				`vertexCount is 0: drawing all ${formatCount(available)} vertices of ${what}`,
				'vertexCount',
			);
		counts = [available];
	}
	const negative = counts.findIndex((count) => !(count >= 0));
	if (negative >= 0)
		throw new BinaryDataError(
			`vertexCount ${counts[negative]} (entry ${negative + 1}) is negative`,
			'vertexCount',
		);
	const total = counts.reduce((sum, count) => sum + count, 0);
	if (total > available) {
		const unit = indexed ? 'indices' : 'vertices';
		throw new BinaryDataError(
			`${what} holds ${formatCount(available)} ${unit}, vertexCount says ${formatCount(total)}`,
			'vertexCount',
		);
	}
	if (primTypes.length < counts.length && primTypes.length > 0)
		warn(
			`${counts.length} vertexCount entries but ${primTypes.length} primType: the last primType is repeated`,
			'primType',
		);
	const ranges = [];
	let start = 0;
	for (let i = 0; i < counts.length; i++) {
		const name = primTypes[Math.min(i, primTypes.length - 1)] ?? 'TRIANGLES';
		let type = primType(name);
		if (!type) {
			// X3DOM draws unknown names as TRIANGLES.
			warn(
				`unknown primType '${name}' drawn as TRIANGLES (known: ${PRIM_TYPE_NAMES.join(', ')})`,
				'primType',
			);
			type = primType('TRIANGLES');
		}
		if (counts[i] > 0) ranges.push({ ...type, start, count: counts[i] });
		start += counts[i];
	}
	return { ranges, total };
}

/** The ranges grouped by three.js primitive, in order of first appearance. */
export function groupByPrimitive(ranges) {
	const groups = new Map();
	for (const range of ranges) {
		if (!groups.has(range.primitive)) groups.set(range.primitive, []);
		groups.get(range.primitive).push(range);
	}
	return [...groups].map(([primitive, members]) => ({ primitive, ranges: members }));
}

const LIST_SIZE = { POINTS: 1, LINES: 2, TRIANGLES: 3 };

/**
 * What one primitive group draws: a draw range of the source index (or of the
 * vertices), or a new index list when the ranges are strips, fans, loops, not
 * contiguous, or need their winding turned (ccw false).
 * @param {Range[]} ranges  of one primitive
 * @param {{ index: Uint16Array | Uint32Array | null, ccw: boolean, vertexCount: number,
 *   warn: (message: string, field: string) => void, forceIndex?: boolean }} options
 *   forceIndex: an index list even for plain ranges (for computing normals over them)
 * @returns {{ index: Uint16Array | Uint32Array | null, generated: boolean, start: number, count: number }}
 *   index null: draw the vertices in order
 */
export function drawElements(ranges, { index, ccw, vertexCount, warn, forceIndex = false }) {
	for (const range of ranges) {
		const size = LIST_SIZE[range.mode];
		if (size > 1 && range.count % size !== 0)
			warn(
				`${range.mode} range of ${formatCount(range.count)} vertices is not a multiple of ${size}: the last ${range.count % size} are not drawn`,
				'vertexCount',
			);
	}
	const primitive = ranges[0].primitive;
	const asList = ranges.every(
		(range, i) =>
			LIST_SIZE[range.mode] !== undefined &&
			(i === 0 || range.start === ranges[i - 1].start + ranges[i - 1].count) &&
			(i === ranges.length - 1 || range.count % LIST_SIZE[range.mode] === 0),
	);
	if (asList && !forceIndex && (ccw || primitive !== 'triangles')) {
		const last = ranges[ranges.length - 1];
		return {
			index,
			generated: false,
			start: ranges[0].start,
			count: last.start + last.count - ranges[0].start,
		};
	}
	return {
		index: listIndex(ranges, index, ccw, vertexCount),
		generated: true,
		start: 0,
		count: Infinity,
	};
}

/** Strips, fans and loops as index lists; degenerate strip triangles (a repeated vertex) are dropped. */
function listIndex(ranges, source, ccw, vertexCount) {
	let capacity = 0;
	for (const { mode, count } of ranges) {
		if (mode === 'LINESTRIP') capacity += 2 * Math.max(0, count - 1);
		else if (mode === 'LINELOOP') capacity += count > 1 ? 2 * count : 0;
		else if (mode === 'TRIANGLESTRIP' || mode === 'TRIANGLEFAN')
			capacity += 3 * Math.max(0, count - 2);
		else capacity += count - (count % LIST_SIZE[mode]);
	}
	const out = vertexCount > 65535 ? new Uint32Array(capacity) : new Uint16Array(capacity);
	let n = 0;
	const at = source ? (e) => source[e] : (e) => e;
	const triangle = (a, b, c) => {
		if (a === b || b === c || a === c) return;
		out[n++] = a;
		out[n++] = ccw ? b : c;
		out[n++] = ccw ? c : b;
	};
	for (const { mode, start, count } of ranges) {
		const end = start + count;
		switch (mode) {
			case 'POINTS':
				for (let e = start; e < end; e++) out[n++] = at(e);
				break;
			case 'LINES':
				for (let e = start; e + 1 < end; e += 2) {
					out[n++] = at(e);
					out[n++] = at(e + 1);
				}
				break;
			case 'LINESTRIP':
			case 'LINELOOP':
				for (let e = start; e + 1 < end; e++) {
					out[n++] = at(e);
					out[n++] = at(e + 1);
				}
				if (mode === 'LINELOOP' && count > 1) {
					out[n++] = at(end - 1);
					out[n++] = at(start);
				}
				break;
			case 'TRIANGLES':
				for (let e = start; e + 2 < end; e += 3) triangle(at(e), at(e + 1), at(e + 2));
				break;
			case 'TRIANGLESTRIP':
				// Every other triangle of a strip is wound the other way round.
				for (let e = start; e + 2 < end; e++) {
					if ((e - start) % 2 === 0) triangle(at(e), at(e + 1), at(e + 2));
					else triangle(at(e + 1), at(e), at(e + 2));
				}
				break;
			case 'TRIANGLEFAN':
				for (let e = start + 1; e + 1 < end; e++) triangle(at(start), at(e), at(e + 1));
				break;
		}
	}
	return n === capacity ? out : out.slice(0, n);
}
