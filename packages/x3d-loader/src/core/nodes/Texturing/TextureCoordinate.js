// TextureCoordinate (Texturing component): Texture coordinates (s, t) per vertex.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TextureCoordinate', {
	component: 'Texturing',
	containerField: 'texCoord',
	fields: {
		point: ['MFVec2f'],
		mapping: ['SFString', ''],
	},
});
