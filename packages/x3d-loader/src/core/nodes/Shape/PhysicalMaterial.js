// PhysicalMaterial (Shape component): Physically based material (metallic-roughness).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PhysicalMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: {
		baseColor: ['SFColor', [1, 1, 1]],
		baseTexture: ['SFNode'],
		baseTextureMapping: ['SFString', ''],
		emissiveColor: ['SFColor', [0, 0, 0]],
		emissiveTexture: ['SFNode'],
		emissiveTextureMapping: ['SFString', ''],
		metallic: ['SFFloat', 1],
		roughness: ['SFFloat', 1],
		metallicRoughnessTexture: ['SFNode'],
		metallicRoughnessTextureMapping: ['SFString', ''],
		normalScale: ['SFFloat', 1],
		normalTexture: ['SFNode'],
		normalTextureMapping: ['SFString', ''],
		occlusionStrength: ['SFFloat', 1],
		occlusionTexture: ['SFNode'],
		occlusionTextureMapping: ['SFString', ''],
		transparency: ['SFFloat', 0],
	},
});
