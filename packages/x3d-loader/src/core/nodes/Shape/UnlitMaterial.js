// UnlitMaterial (Shape component): A material that is not lit: emissiveColor only.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('UnlitMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: {
		emissiveColor: ['SFColor', [1, 1, 1]],
		emissiveTexture: ['SFNode'],
		emissiveTextureMapping: ['SFString', ''],
		normalScale: ['SFFloat', 1],
		normalTexture: ['SFNode'],
		normalTextureMapping: ['SFString', ''],
		transparency: ['SFFloat', 0],
	},
});
