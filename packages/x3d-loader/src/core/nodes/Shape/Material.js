// Material (Shape component): Phong material parameters (19775-1, 12.4.4).
import { defineNode } from '../../node.js';
import { materialTextureFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Material', {
	component: 'Shape',
	containerField: 'material',
	fields: {
		ambientIntensity: ['SFFloat', 0.2],
		ambientTexture: ['SFNode'],
		ambientTextureMapping: ['SFString', ''],
		diffuseColor: ['SFColor', [0.8, 0.8, 0.8]],
		diffuseTexture: ['SFNode'],
		diffuseTextureMapping: ['SFString', ''],
		emissiveColor: ['SFColor', [0, 0, 0]],
		...materialTextureFields,
		shininess: ['SFFloat', 0.2],
		shininessTexture: ['SFNode'],
		shininessTextureMapping: ['SFString', ''],
		specularColor: ['SFColor', [0, 0, 0]],
		specularTexture: ['SFNode'],
		specularTextureMapping: ['SFString', ''],
		transparency: ['SFFloat', 0],
	},
});
