// Cylinder (19775-1, 13.3.3): side, top and bottom as asked (see
// ../../geometry/primitives.js for the layout and texture mapping). The number of
// segments is X3DOM's subdivision (32).
import CylinderType from '../../../core/nodes/Geometry3D/Cylinder.js';
import { boundedSubdivision, roundGeometry } from '../../geometry/primitives.js';

/** @returns {Promise<import('../../../../types/index.js').GeometryPart | null>} */
async function geometry(node, context) {
	const f = node.fields;
	if (!(f.radius > 0 && f.height > 0)) {
		const field = f.radius > 0 ? 'height' : 'radius';
		context.warn(node, `${field} ${f[field]} is not positive; left out`, { field });
		return null;
	}
	const cylinder = roundGeometry({
		bottomRadius: f.radius,
		topRadius: f.radius,
		height: f.height,
		side: f.side,
		top: f.top,
		bottom: f.bottom,
		segments: boundedSubdivision(f.subdivision, 4, node, context),
	});
	if (!cylinder) return null; // side, top and bottom all FALSE: nothing to draw
	return {
		geometry: cylinder,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: f.solid !== false,
	};
}

export default { type: CylinderType, geometry, sharesGeometryByValue: true };
