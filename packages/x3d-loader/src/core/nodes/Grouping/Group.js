// Group (Grouping component): Groups children.
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Group', {
	component: 'Grouping',
	containerField: 'children',
	fields: {
		...groupingFields,
	},
});
