// TwoSidedMaterial (X3D 3, deprecated by X3D 4's Appearance.backMaterial): faces
// as Material's, with back faces of their own back* colours when
// separateBackColor is set (drawn as a second mesh, see ./Shape.js), else
// both sides alike; lines and points are X3D's (../../materials.js).
import { DoubleSide } from 'three';
import TwoSidedMaterialType from '../../../core/nodes/Shape/TwoSidedMaterial.js';
import { materialSpaceOf, phongMaterial, unlitMaterial } from '../../materials.js';
import MaterialHandler from './Material.js';

/** @type {import('../../../../types/index.js').NodeHandler['material']} */
function material(node, part, context, { texture }) {
	if (part.primitive !== 'triangles') return null;
	const f = node.fields;
	const space = materialSpaceOf(node, context);
	const front =
		part.lit === false
			? unlitMaterial(part, f.diffuseColor, texture, f.transparency, space)
			: phongMaterial(f, texture, part, space);
	// This node decides its back faces (Appearance.backMaterial does not).
	if (f.separateBackColor) {
		const back = phongMaterial(backFieldsOf(f), texture, part, space);
		back.userData.x3d = { type: 'TwoSidedMaterial (back)' };
		front.userData.backMaterial = back;
	} else {
		front.side = DoubleSide;
		front.userData.backMaterial = null;
	}
	return front;
}

/** The back* fields under the names of the front ones. */
function backFieldsOf(f) {
	return {
		diffuseColor: f.backDiffuseColor,
		specularColor: f.backSpecularColor,
		emissiveColor: f.backEmissiveColor,
		shininess: f.backShininess,
		transparency: f.backTransparency,
		ambientIntensity: f.backAmbientIntensity,
	};
}

export default {
	type: TwoSidedMaterialType,
	material,
	// The front fields animate as Material's (the back* fields are not animated).
	targets: MaterialHandler.targets,
};
