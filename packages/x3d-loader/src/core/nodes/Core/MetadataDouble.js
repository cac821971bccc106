// MetadataDouble (Core component): A named list of doubles attached to a node (kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('MetadataDouble', {
	component: 'Core',
	containerField: 'metadata',
	fields: {
		name: ['SFString', ''],
		reference: ['SFString', ''],
		value: ['MFDouble'],
	},
});
