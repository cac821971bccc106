// Text (Text component, 19775-1 15.4.2): flat text in the z = 0 plane, laid out by its FontStyle.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Text', {
	component: 'Text',
	containerField: 'geometry',
	fields: {
		fontStyle: ['SFNode'],
		length: ['MFFloat'], // [0,∞): each line's length along its major direction; 0 = natural
		maxExtent: ['SFFloat', 0], // [0,∞): 0 = no limit
		string: ['MFString'], // one line each
		solid: ['SFBool', false],
	},
});
