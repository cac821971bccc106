// StaticGroup (Grouping component): Groups children that never change.
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('StaticGroup', {
	component: 'Grouping',
	containerField: 'children',
	fields: {
		...groupingFields,
	},
});
