// MetadataBoolean (Core component): A named list of booleans attached to a node (kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('MetadataBoolean', {
	component: 'Core',
	containerField: 'metadata',
	fields: {
		name: ['SFString', ''],
		reference: ['SFString', ''],
		value: ['MFBool'],
	},
});
