// PointSet: one point per coordinate, coloured by Color/ColorRGBA (per point),
// with optional normals (X3D 4) for lit points.
import { BufferGeometry, Float32BufferAttribute } from 'three';
import PointSetType from '../../../core/nodes/Rendering/PointSet.js';
import {
	readColors,
	readCoordinates,
	readNormals,
	setFiniteBounds,
} from '../../geometry/attributes.js';

async function geometry(node, context) {
	const coords = readCoordinates(node, context);
	if (!coords) {
		context.warn(node, 'no Coordinate; nothing to draw', { field: 'coord' });
		return null;
	}
	if (coords.count === 0) return null;
	const result = new BufferGeometry();
	result.setAttribute('position', new Float32BufferAttribute(coords.positions, 3));
	const part = { geometry: result, primitive: 'points', matrix: coords.matrix ?? undefined };
	const colors = readColors(node, context);
	if (colors) {
		if (colors.count === coords.count) {
			result.setAttribute('color', new Float32BufferAttribute(colors.colors, colors.components));
			part.vertexColors = true;
			part.vertexAlpha = colors.components === 4;
		} else {
			context.warn(node, `${colors.count} colours for ${coords.count} points; colours left out`, {
				field: 'color',
			});
		}
	}
	const normals = readNormals(node, context);
	if (normals) {
		if (normals.count === coords.count) {
			result.setAttribute('normal', new Float32BufferAttribute(normals.normals, 3));
			part.normals = true;
		} else {
			context.warn(node, `${normals.count} normals for ${coords.count} points; normals left out`, {
				field: 'normal',
			});
		}
	}
	setFiniteBounds(result, coords.positions);
	return part;
}

export default { type: PointSetType, geometry };
