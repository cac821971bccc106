// Shape (Shape component): A geometry with an appearance.
import { defineNode } from '../../node.js';
import { boundedObjectFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Shape', {
	component: 'Shape',
	containerField: 'children',
	fields: {
		appearance: ['SFNode'],
		geometry: ['SFNode'],
		...boundedObjectFields,
		castShadow: ['SFBool', true],
	},
});
