// PointSet: one point per coordinate, coloured by Color/ColorRGBA (per point),
// with optional normals (X3D 4) for lit points. The parsed arrays are uploaded
// as they are (no copies; colours stay sRGB and are decoded in the shader), so a
// million-point cloud costs no CPU pass beyond its bounds.
import { BufferAttribute, BufferGeometry } from 'three';
import PointSetType from '../../../core/nodes/Rendering/PointSet.js';
import {
	requireCoordinates,
	readNormals,
	readColors,
	setFiniteBounds,
} from '../../geometry/attributes.js';

async function geometry(node, context) {
	const coords = requireCoordinates(node, context);
	if (!coords) return null;
	if (coords.count === 0) return null;
	const result = new BufferGeometry();
	result.setAttribute('position', new BufferAttribute(coords.positions, 3));
	/** @type {import('../../../../types/index.js').GeometryPart} */
	const part = { geometry: result, primitive: 'points', matrix: coords.matrix ?? undefined };
	const colors = readColors(node, context, 'srgb');
	if (colors) {
		if (colors.count === coords.count) {
			result.setAttribute('color', new BufferAttribute(colors.colors, colors.components));
			part.vertexColors = true;
			part.vertexAlpha = colors.components === 4;
			part.colorSpace = 'srgb';
		} else {
			context.warn(node, `${colors.count} colours for ${coords.count} points; colours left out`, {
				field: 'color',
			});
		}
	}
	const normals = readNormals(node, context);
	if (normals) {
		if (normals.count === coords.count) {
			result.setAttribute('normal', new BufferAttribute(normals.normals, 3));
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
