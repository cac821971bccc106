// Cone (19775-1, 13.3.2): side and bottom as asked (see
// ../../geometry/primitives.js for the layout and texture mapping). The number of
// segments is X3DOM's subdivision (32).
import ConeType from '../../../core/nodes/Geometry3D/Cone.js';
import { boundedSubdivision, roundGeometry } from '../../geometry/primitives.js';

/** @returns {Promise<import('../../../../types/index.js').GeometryPart | null>} */
async function geometry(node, context) {
	const f = node.fields;
	if (!(f.bottomRadius > 0 && f.height > 0)) {
		const field = f.bottomRadius > 0 ? 'height' : 'bottomRadius';
		context.warn(node, `${field} ${f[field]} is not positive; left out`, { field });
		return null;
	}
	const cone = roundGeometry({
		bottomRadius: f.bottomRadius,
		topRadius: 0,
		height: f.height,
		side: f.side,
		top: false,
		bottom: f.bottom,
		segments: boundedSubdivision(f.subdivision, 3, node, context),
	});
	if (!cone) return null; // side and bottom FALSE: nothing to draw
	return {
		geometry: cone,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: f.solid !== false,
	};
}

export default { type: ConeType, geometry, sharesGeometryByValue: true };
