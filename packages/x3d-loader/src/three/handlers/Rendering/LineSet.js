// LineSet (19775-1, 11.4.6): polylines of vertexCount consecutive coordinates
// each, drawn as one LineSegments geometry. Colours per vertex (one per
// coordinate). Lines are unlit: no normals. Counts below 2 are skipped with a
// warning; polylines beyond the coordinates are left out.
import { BufferAttribute, BufferGeometry, Float32BufferAttribute } from 'three';
import LineSetType from '../../../core/nodes/Rendering/LineSet.js';
import { readColors, requireCoordinates, setFiniteBounds } from '../../geometry/attributes.js';
import { indexArray, plural } from '../../geometry/indexed.js';
import { propertyCount, warnUnsupportedFields } from '../../geometry/properties.js';

async function geometry(node, context) {
	const coords = requireCoordinates(node, context);
	if (!coords) return null;
	warnUnsupportedFields(node, context);
	const counts = node.fields.vertexCount;
	const coordCount = coords.count;
	if (coordCount === 0 || counts.length === 0) return null;
	const segments = new Int32Array(2 * coordCount);
	let segmentLength = 0;
	let start = 0;
	let short = 0;
	for (let s = 0; s < counts.length; s++) {
		const n = counts[s];
		if (start + Math.max(0, n) > coordCount) {
			context.warn(
				node,
				`polyline ${s} needs coordinates up to ${start + n}, there are ${coordCount}; it and the ${plural(counts.length - s - 1, 'polyline')} after it left out`,
				{ field: 'vertexCount' },
			);
			break;
		}
		if (n < 2) short++;
		else {
			for (let k = 1; k < n; k++) {
				segments[segmentLength++] = start + k - 1;
				segments[segmentLength++] = start + k;
			}
		}
		start += Math.max(0, n);
	}
	if (short > 0)
		context.warn(node, `${plural(short, 'polyline')} of fewer than 2 vertices skipped`, {
			field: 'vertexCount',
		});
	if (segmentLength === 0) return null;
	const result = new BufferGeometry();
	result.setAttribute('position', new BufferAttribute(coords.positions, 3)); // the parsed array, no copy
	/** @type {import('../../../../types/index.js').GeometryPart} */
	const part = { geometry: result, primitive: 'lines', colorSpace: 'linear' };
	const colors = propertyCount(readColors(node, context), node, context, 'color', 'colours');
	if (colors) {
		if (colors.count >= start) {
			const values =
				colors.count === coordCount
					? colors.colors
					: fit(colors.colors, colors.components, coordCount);
			result.setAttribute('color', new Float32BufferAttribute(values, colors.components));
			part.vertexColors = true;
			part.vertexAlpha = colors.components === 4;
		} else {
			context.warn(node, `${colors.count} colours for ${start} vertices; colours left out`, {
				field: 'color',
			});
		}
	}
	const index = indexArray(segmentLength, coordCount);
	index.set(segments.subarray(0, segmentLength));
	result.setIndex(new BufferAttribute(index, 1));
	setFiniteBounds(result, coords.positions.subarray(0, start * 3));
	if (coords.matrix) part.matrix = coords.matrix;
	return part;
}

/** Colours cut or padded (with zeros, never drawn) to one per coordinate. */
function fit(colors, components, count) {
	const out = new Float32Array(count * components);
	out.set(colors.subarray(0, Math.min(colors.length, out.length)));
	return out;
}

export default { type: LineSetType, geometry };
