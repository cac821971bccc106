// ImageTexture (Texturing component): A texture from an image file (PNG, JPEG, GIF).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('ImageTexture', {
	component: 'Texturing',
	containerField: 'texture',
	fields: {
		description: ['SFString', ''],
		url: ['MFString'],
		repeatS: ['SFBool', true],
		repeatT: ['SFBool', true],
		textureProperties: ['SFNode'],
		flipVertically: ['SFBool', false],
		crossOrigin: ['SFString', ''],
		scale: ['SFBool', true],
		origChannelCount: ['SFInt32', 0],
		hideChildren: ['SFBool', true],
	},
});
