// PhysicalMaterial (Shape component): Physically based material (metallic-roughness).
import { defineNode } from '../../node.js';
import { materialTextureFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('PhysicalMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: {
		baseColor: ['SFColor', [1, 1, 1]],
		baseTexture: ['SFNode'],
		baseTextureMapping: ['SFString', ''],
		emissiveColor: ['SFColor', [0, 0, 0]],
		...materialTextureFields,
		metallic: ['SFFloat', 1],
		roughness: ['SFFloat', 1],
		metallicRoughnessTexture: ['SFNode'],
		metallicRoughnessTextureMapping: ['SFString', ''],
		transparency: ['SFFloat', 0],
		// X3DOM's glTF-style PhysicalMaterial (before X3D 4.0 named it)
		model: ['SFString', 'roughnessMetallic'],
		baseColorFactor: ['SFColorRGBA', [1, 1, 1, 1]],
		metallicFactor: ['SFFloat', 1],
		roughnessFactor: ['SFFloat', 1],
		emissiveFactor: ['SFColor', [0, 0, 0]],
		diffuseFactor: ['SFColorRGBA', [1, 1, 1, 1]],
		specularFactor: ['SFColor', [1, 1, 1]],
		glossinessFactor: ['SFFloat', 1],
		alphaMode: ['SFString', 'OPAQUE'],
		alphaCutoff: ['SFFloat', 0.5],
	},
});
