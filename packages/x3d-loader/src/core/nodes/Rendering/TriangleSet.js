// TriangleSet (Rendering component): Triangles, three coordinates each.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TriangleSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		coord: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
		texCoord: ['SFNode'],
		ccw: ['SFBool', true],
		colorPerVertex: ['SFBool', true],
		normalPerVertex: ['SFBool', true],
		solid: ['SFBool', true],
	},
});
