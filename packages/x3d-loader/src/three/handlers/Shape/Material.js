// Material (X3D 4.0, 12.4.4): faces as MeshPhongMaterial lit by X3D's equation
// (../../shading/), in diffuseColor unlit where the geometry turns lighting off;
// lines and points are X3D's (../../materials.js).
import MaterialType from '../../../core/nodes/Shape/Material.js';
import {
	materialMaps,
	materialSpaceOf,
	phongMaterial,
	unlitMaterial,
	withMaps,
	materialTargets,
} from '../../materials.js';

/** Texture fields → three.js maps, and the fields drawn without. */
const MAPS = {
	diffuseTexture: 'map',
	emissiveTexture: 'emissiveMap',
	normalTexture: 'normalMap',
	occlusionTexture: 'aoMap',
	specularTexture: 'specularMap',
};
const UNAPPLIED = ['ambientTexture', 'shininessTexture'];

/** @type {import('../../../../types/index.js').NodeHandler['material']} */
async function material(node, part, context, { texture }) {
	if (part.primitive !== 'triangles') return null;
	const maps = await materialMaps(node, context, MAPS, UNAPPLIED);
	const f = node.fields;
	const space = materialSpaceOf(node, context);
	if (part.lit === false)
		return unlitMaterial(part, f.diffuseColor, maps.map ?? texture, f.transparency, space);
	return withMaps(phongMaterial(f, maps.map ?? texture, part, space), maps, texture, f);
}

export default {
	type: MaterialType,
	material,
	targets: materialTargets(
		'diffuseColor',
		'emissiveColor',
		'specularColor',
		'transparency',
		'shininess',
	),
};
