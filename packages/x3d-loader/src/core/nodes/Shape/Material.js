// Material (Shape component): Phong material parameters (19775-1, 12.4.4).
import { defineNode } from '../../node.js';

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
		emissiveTexture: ['SFNode'],
		emissiveTextureMapping: ['SFString', ''],
		normalScale: ['SFFloat', 1],
		normalTexture: ['SFNode'],
		normalTextureMapping: ['SFString', ''],
		occlusionStrength: ['SFFloat', 1],
		occlusionTexture: ['SFNode'],
		occlusionTextureMapping: ['SFString', ''],
		shininess: ['SFFloat', 0.2],
		shininessTexture: ['SFNode'],
		shininessTextureMapping: ['SFString', ''],
		specularColor: ['SFColor', [0, 0, 0]],
		specularTexture: ['SFNode'],
		specularTextureMapping: ['SFString', ''],
		transparency: ['SFFloat', 0],
	},
});
