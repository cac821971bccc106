// PixelTexture (Texturing component): A texture given inline as an SFImage.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PixelTexture', {
	component: 'Texturing',
	containerField: 'texture',
	fields: {
		description: ['SFString', ''],
		image: ['SFImage', { width: 0, height: 0, components: 0, pixels: new Uint32Array(0) }],
		repeatS: ['SFBool', true],
		repeatT: ['SFBool', true],
		textureProperties: ['SFNode'],
		origChannelCount: ['SFInt32', 0],
	},
});
