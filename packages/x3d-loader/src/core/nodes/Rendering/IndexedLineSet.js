// IndexedLineSet (Rendering component): Polylines given by indices, -1 separated.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('IndexedLineSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		coord: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
		colorIndex: ['MFInt32'],
		colorPerVertex: ['SFBool', true],
		coordIndex: ['MFInt32'],
	},
});
