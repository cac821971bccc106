// Appearance (Shape component): Material, texture and point/line properties of a Shape.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Appearance', {
	component: 'Shape',
	containerField: 'appearance',
	fields: {
		acousticProperties: ['SFNode'],
		fillProperties: ['SFNode'],
		lineProperties: ['SFNode'],
		material: ['SFNode'],
		backMaterial: ['SFNode'],
		pointProperties: ['SFNode'],
		shaders: ['MFNode'],
		texture: ['SFNode'],
		textureTransform: ['SFNode'],
		alphaCutoff: ['SFFloat', 0.5],
		alphaMode: ['SFString', 'AUTO'],
		blendMode: ['SFNode'],
		depthMode: ['SFNode'],
		colorMaskMode: ['SFNode'],
		// X3DOM: transparency sorting and alpha clipping
		sortType: ['SFString', 'auto'],
		sortKey: ['SFInt32', 0],
		alphaClipThreshold: ['SFFloat', 0.1],
	},
});
