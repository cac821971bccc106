// Sphere (19775-1, 13.3.7): three.js's SphereGeometry started a quarter turn
// earlier (phiStart −π/2) so that its texture seam is X3D's: S = 0 at the back
// (−Z), growing counterclockwise seen from above (−X 0.25, +Z 0.5, +X 0.75); T from
// 0 at the south pole to 1 at the north pole. subdivision is X3DOM's
// (latitude bands, longitude bands), 24 × 24 by default.
import { SphereGeometry } from 'three';
import SphereType from '../../../core/nodes/Geometry3D/Sphere.js';
import { boundedSubdivision } from '../../geometry/primitives.js';

/** @returns {Promise<import('../../../../types/index.js').GeometryPart | null>} */
async function geometry(node, context) {
	const { radius, subdivision } = node.fields;
	if (!(radius > 0)) {
		context.warn(node, `radius ${radius} is not positive; left out`, { field: 'radius' });
		return null;
	}
	let latitude = Math.max(2, Math.floor(subdivision[0]) || 24);
	let longitude = Math.max(3, Math.floor(subdivision[1]) || 24);
	// (latitude + 1) × (longitude + 1) vertices: both bands shrink alike to fit the limit.
	const bounded = boundedSubdivision(latitude * longitude, 1, node, context);
	if (bounded < latitude * longitude) {
		const shrink = Math.sqrt(bounded / (latitude * longitude));
		latitude = Math.max(2, Math.floor(latitude * shrink));
		longitude = Math.max(3, Math.floor(longitude * shrink));
	}
	const sphere = new SphereGeometry(radius, longitude, latitude, -Math.PI / 2, Math.PI * 2);
	sphere.computeBoundingSphere();
	return {
		geometry: sphere,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: node.fields.solid !== false,
	};
}

export default { type: SphereType, geometry, sharesGeometryByValue: true };
