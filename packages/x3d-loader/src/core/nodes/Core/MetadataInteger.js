// MetadataInteger (Core component): A named list of integers attached to a node (kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('MetadataInteger', {
	component: 'Core',
	containerField: 'metadata',
	fields: {
		name: ['SFString', ''],
		reference: ['SFString', ''],
		value: ['MFInt32'],
	},
});
