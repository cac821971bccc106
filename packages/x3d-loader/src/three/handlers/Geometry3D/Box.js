// Box (19775-1, 13.3.1): three.js's BoxGeometry, whose faces and texture
// mapping are X3D's (each face's image upright seen from outside with +Y up;
// the top upright with −Z up, the bottom with +Z up).
import { BoxGeometry } from 'three';
import BoxType from '../../../core/nodes/Geometry3D/Box.js';

/** @returns {Promise<import('../../../../types/index.js').GeometryPart | null>} */
async function geometry(node, context) {
	const size = node.fields.size;
	if (!(size[0] > 0 && size[1] > 0 && size[2] > 0)) {
		context.warn(node, `size ${size.join(' ')} is not positive; left out`, { field: 'size' });
		return null;
	}
	const box = new BoxGeometry(size[0], size[1], size[2]);
	box.clearGroups(); // one material for all faces
	box.computeBoundingSphere();
	return {
		geometry: box,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: node.fields.solid !== false,
	};
}

export default { type: BoxType, geometry, sharesGeometryByValue: true };
