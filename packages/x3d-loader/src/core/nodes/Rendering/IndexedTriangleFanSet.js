// IndexedTriangleFanSet (Rendering component): Indexed triangle fans, -1 separated.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('IndexedTriangleFanSet', {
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
		index: ['MFInt32'],
	},
});
