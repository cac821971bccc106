// Billboard (Navigation component): Children that turn to face the viewer (built as a plain group).
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Billboard', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		...groupingFields,
		axisOfRotation: ['SFVec3f', [0, 1, 0]],
	},
});
