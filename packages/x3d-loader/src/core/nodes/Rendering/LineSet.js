// LineSet (Rendering component): Polylines given by vertex counts.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('LineSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		coord: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
		vertexCount: ['MFInt32'],
	},
});
