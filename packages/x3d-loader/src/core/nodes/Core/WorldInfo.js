// WorldInfo (Core component): Title and information about the world (kept in the result's metadata).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('WorldInfo', {
	component: 'Core',
	containerField: 'children',
	fields: {
		info: ['MFString'],
		title: ['SFString', ''],
	},
});
