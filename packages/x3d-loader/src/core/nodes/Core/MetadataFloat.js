// MetadataFloat (Core component): A named list of floats attached to a node (kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('MetadataFloat', {
	component: 'Core',
	containerField: 'metadata',
	fields: {
		name: ['SFString', ''],
		reference: ['SFString', ''],
		value: ['MFFloat'],
	},
});
