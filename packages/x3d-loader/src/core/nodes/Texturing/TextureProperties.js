// TextureProperties (Texturing component): Sampling settings of a texture.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TextureProperties', {
	component: 'Texturing',
	containerField: 'textureProperties',
	fields: {
		anisotropicDegree: ['SFFloat', 1],
		borderColor: ['SFColorRGBA', [0, 0, 0, 0]],
		borderWidth: ['SFInt32', 0],
		boundaryModeS: ['SFString', 'REPEAT'],
		boundaryModeT: ['SFString', 'REPEAT'],
		boundaryModeR: ['SFString', 'REPEAT'],
		magnificationFilter: ['SFString', 'FASTEST'],
		minificationFilter: ['SFString', 'FASTEST'],
		textureCompression: ['SFString', 'FASTEST'],
		texturePriority: ['SFFloat', 0],
		generateMipMaps: ['SFBool', false],
	},
});
