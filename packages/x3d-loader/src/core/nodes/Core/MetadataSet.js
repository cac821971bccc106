// MetadataSet (Core component): A named set of metadata nodes (kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('MetadataSet', {
	component: 'Core',
	containerField: 'metadata',
	fields: {
		name: ['SFString', ''],
		reference: ['SFString', ''],
		value: ['MFNode'],
	},
});
