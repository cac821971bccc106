// UnlitMaterial (X3D 4.0, 12.4.8): faces in emissiveColor (or the vertex colours),
// lit or not; lines and points are X3D's (../../materials.js).
import UnlitMaterialType from '../../../core/nodes/Shape/UnlitMaterial.js';
import { materialMaps, materialSpaceOf, unlitMaterial, materialTargets } from '../../materials.js';

/** @type {import('../../../../types/index.js').NodeHandler['material']} */
async function material(node, part, context, { texture }) {
	if (part.primitive !== 'triangles') return null;
	const maps = await materialMaps(node, context, { emissiveTexture: 'map' }, ['normalTexture']);
	const f = node.fields;
	return unlitMaterial(
		part,
		f.emissiveColor,
		maps.map ?? texture,
		f.transparency,
		materialSpaceOf(node, context),
	);
}

export default {
	type: UnlitMaterialType,
	material,
	targets: materialTargets('emissiveColor', 'transparency'),
};
