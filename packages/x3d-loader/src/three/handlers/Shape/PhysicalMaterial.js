// PhysicalMaterial (X3D 4.0, 12.4.6): faces as three.js's MeshStandardMaterial
// (glTF's metallic-roughness model, in linear RGB), in baseColor unlit where the
// geometry turns lighting off; lines and points are X3D's (../../materials.js).
import { MeshStandardMaterial } from 'three';
import PhysicalMaterialType from '../../../core/nodes/Shape/PhysicalMaterial.js';
import { colorIn } from '../../shading/color-model.js';
import {
	materialMaps,
	materialSpaceOf,
	sideAndColors,
	unlitMaterial,
	withMaps,
	withTransparency,
	materialTargets,
} from '../../materials.js';

/** Texture fields → three.js maps; metallicRoughness holds glTF's channels, as three.js reads them. */
const MAPS = {
	baseTexture: 'map',
	emissiveTexture: 'emissiveMap',
	normalTexture: 'normalMap',
	occlusionTexture: 'aoMap',
	metallicRoughnessTexture: ['metalnessMap', 'roughnessMap'],
};

/** X3DOM wrote glTF's names (baseColorFactor…) before X3D 4.0 named the fields. */
const x3dom = (node, name, x3dName) => (node.has(name) ? node.fields[name] : node.fields[x3dName]);

/** @type {import('../../../../types/index.js').NodeHandler['material']} */
async function material(node, part, context, { texture }) {
	if (part.primitive !== 'triangles') return null;
	const maps = await materialMaps(node, context, MAPS);
	const f = node.fields;
	const space = materialSpaceOf(node, context);
	const baseColor = x3dom(node, 'baseColorFactor', 'baseColor');
	if (part.lit === false)
		return unlitMaterial(part, baseColor, maps.map ?? texture, f.transparency, space);
	const standard = new MeshStandardMaterial({
		...sideAndColors(part),
		color: part.vertexColors ? 0xffffff : colorIn(space, baseColor),
		emissive: colorIn(space, x3dom(node, 'emissiveFactor', 'emissiveColor')),
		metalness: x3dom(node, 'metallicFactor', 'metallic'),
		roughness: x3dom(node, 'roughnessFactor', 'roughness'),
	});
	withMaps(standard, maps, texture, f);
	const transparency = node.has('baseColorFactor') ? 1 - f.baseColorFactor[3] : f.transparency;
	return withTransparency(standard, transparency, part, space);
}

export default {
	type: PhysicalMaterialType,
	material,
	targets: materialTargets('baseColor', 'emissiveColor', 'transparency', 'metallic', 'roughness'),
};
