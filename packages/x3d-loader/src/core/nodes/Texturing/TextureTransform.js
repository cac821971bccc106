// TextureTransform (Texturing component): A 2D transform of texture coordinates: -C·S·R·C·T.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TextureTransform', {
	component: 'Texturing',
	containerField: 'textureTransform',
	fields: {
		center: ['SFVec2f', [0, 0]],
		rotation: ['SFFloat', 0],
		scale: ['SFVec2f', [1, 1]],
		translation: ['SFVec2f', [0, 0]],
	},
});
