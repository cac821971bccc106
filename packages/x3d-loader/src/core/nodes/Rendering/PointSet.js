// PointSet (Rendering component): Points, one per coordinate.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PointSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		coord: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
	},
});
