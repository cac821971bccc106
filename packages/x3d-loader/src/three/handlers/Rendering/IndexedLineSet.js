// IndexedLineSet (19775-1, 11.4.4): polylines of coordIndex, -1 separated (the
// last may end without -1), drawn as one LineSegments geometry (a segment per
// pair of consecutive vertices). Colours per vertex (colorIndex, or coordIndex
// when empty) or per polyline (colorPerVertex FALSE: colorIndex per polyline,
// or polyline order). Lines are unlit: no normals. Polylines of one vertex are
// skipped; a polyline with an index out of range is left out, with a warning.
import { BufferAttribute, BufferGeometry, Float32BufferAttribute } from 'three';
import IndexedLineSetType from '../../../core/nodes/Rendering/IndexedLineSet.js';
import { readColors, requireCoordinates, setFiniteBounds } from '../../geometry/attributes.js';
import { IndexProblems, indexArray, plural } from '../../geometry/indexed.js';
import { propertyCount, warnUnsupportedFields } from '../../geometry/properties.js';

async function geometry(node, context) {
	const coords = requireCoordinates(node, context);
	if (!coords) return null;
	warnUnsupportedFields(node, context);
	if (coords.count === 0 || node.fields.coordIndex.length === 0) return null;
	const colors = propertyCount(readColors(node, context), node, context, 'color', 'colours');
	const lines = polylines(node, context, coords.count, colors);
	return lines && linesPart(node.fields.coordIndex, coords, colors, lines);
}

/**
 * The corners kept (positions in coordIndex), each one's colour, and the segments
 * between them; polylines of one vertex and those with a bad index are reported.
 */
function polylines(node, context, coordCount, colors) {
	const { coordIndex, colorIndex, colorPerVertex: perVertex } = node.fields;
	const problems = new IndexProblems(context, node, 'polyline');
	const indices = { coordIndex, colorIndex, perVertex, coordCount, colors, problems };
	const cornerAt = new Int32Array(coordIndex.length);
	const cornerColor = colors ? new Int32Array(coordIndex.length) : null;
	const segments = new Int32Array(Math.max(0, 2 * (coordIndex.length - 1)));
	let segmentLength = 0;
	let corners = 0;
	let line = 0;
	let short = 0;
	let start = 0;
	for (let k = 0; k <= coordIndex.length; k++) {
		if (k < coordIndex.length && coordIndex[k] >= 0) continue;
		const n = k - start;
		if (n === 1) short++;
		if (n >= 2) {
			if (validPolyline(indices, start, k, line)) {
				for (let j = start; j < k; j++) {
					cornerAt[corners] = j;
					if (cornerColor) {
						cornerColor[corners] = perVertex
							? colorIndex.length
								? colorIndex[j]
								: coordIndex[j]
							: colorIndex.length
								? colorIndex[line]
								: line;
					}
					if (j > start) {
						segments[segmentLength++] = corners - 1;
						segments[segmentLength++] = corners;
					}
					corners++;
				}
			} else {
				problems.leftOut++;
			}
		}
		if (n > 0) line++;
		start = k + 1;
	}
	if (short > 0)
		context.warn(node, `${plural(short, 'polyline')} of a single vertex skipped`, {
			field: 'coordIndex',
		});
	problems.report(line - short - problems.leftOut);
	if (segmentLength === 0) return null;
	return { cornerAt, cornerColor, corners, segments: segments.subarray(0, segmentLength) };
}

/** Whether the polyline coordIndex[from, to) has its coordinates and colours; its bad indices are noted. */
function validPolyline(
	{ coordIndex, colorIndex, perVertex, coordCount, colors, problems },
	from,
	to,
	polyline,
) {
	let ok = true;
	for (let j = from; j < to; j++) {
		if (coordIndex[j] >= coordCount) {
			problems.badIndex('coordIndex', coordIndex, j, coordCount, 'coordinates');
			ok = false;
		}
	}
	if (!colors) return ok;
	const count = colors.count;
	if (!perVertex) {
		if (colorIndex.length === 0) {
			if (polyline >= count) {
				problems.note(
					'color',
					() => `${count} colours for more polylines (one per polyline, in order)`,
				);
				ok = false;
			}
		} else if (
			polyline >= colorIndex.length ||
			colorIndex[polyline] < 0 ||
			colorIndex[polyline] >= count
		) {
			problems.badIndex('colorIndex', colorIndex, polyline, count, 'colours');
			ok = false;
		}
		return ok;
	}
	for (let j = from; j < to; j++) {
		if (colorIndex.length === 0) {
			if (coordIndex[j] >= count) {
				const value = coordIndex[j];
				problems.note(
					'color',
					() =>
						`${count} colours for coordIndex ${value} at position ${j} (colorIndex is empty, so coordIndex indexes them)`,
				);
				ok = false;
			}
		} else if (j >= colorIndex.length || colorIndex[j] < 0 || colorIndex[j] >= count) {
			problems.badIndex('colorIndex', colorIndex, j, count, 'colours');
			ok = false;
		}
	}
	return ok;
}

/** The LineSegments part: a vertex per kept corner (position and colour), an index pair per segment. */
function linesPart(coordIndex, coords, colors, { cornerAt, cornerColor, corners, segments }) {
	const positions = coords.positions;
	const position = new Float32Array(corners * 3);
	for (let c = 0; c < corners; c++) {
		const p = coordIndex[cornerAt[c]] * 3;
		position[c * 3] = positions[p];
		position[c * 3 + 1] = positions[p + 1];
		position[c * 3 + 2] = positions[p + 2];
	}
	const result = new BufferGeometry();
	result.setAttribute('position', new Float32BufferAttribute(position, 3));
	/** @type {import('../../../../types/index.js').GeometryPart} */
	const part = { geometry: result, primitive: 'lines', colorSpace: 'linear' };
	if (colors) {
		const size = colors.components;
		const out = new Float32Array(corners * size);
		for (let c = 0; c < corners; c++) {
			const i = cornerColor[c] * size;
			for (let j = 0; j < size; j++) out[c * size + j] = colors.colors[i + j];
		}
		result.setAttribute('color', new Float32BufferAttribute(out, size));
		part.vertexColors = true;
		part.vertexAlpha = size === 4;
	}
	const index = indexArray(segments.length, corners);
	index.set(segments);
	result.setIndex(new BufferAttribute(index, 1));
	setFiniteBounds(result, position);
	if (coords.matrix) part.matrix = coords.matrix;
	return part;
}

export default { type: IndexedLineSetType, geometry };
