// TwoSidedMaterial (Shape component): Separate front and back Phong materials (X3D 3; deprecated in 4.0 for Appearance.backMaterial).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TwoSidedMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: {
		ambientIntensity: ['SFFloat', 0.2],
		backAmbientIntensity: ['SFFloat', 0.2],
		backDiffuseColor: ['SFColor', [0.8, 0.8, 0.8]],
		backEmissiveColor: ['SFColor', [0, 0, 0]],
		backShininess: ['SFFloat', 0.2],
		backSpecularColor: ['SFColor', [0, 0, 0]],
		backTransparency: ['SFFloat', 0],
		diffuseColor: ['SFColor', [0.8, 0.8, 0.8]],
		emissiveColor: ['SFColor', [0, 0, 0]],
		shininess: ['SFFloat', 0.2],
		separateBackColor: ['SFBool', false],
		specularColor: ['SFColor', [0, 0, 0]],
		transparency: ['SFFloat', 0],
	},
});
