// Transform (Grouping component): Groups children in a local coordinate system: T·C·R·SR·S·-SR·-C.
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Transform', {
	component: 'Grouping',
	containerField: 'children',
	fields: {
		...groupingFields,
		center: ['SFVec3f', [0, 0, 0]],
		rotation: ['SFRotation', [0, 0, 1, 0]],
		scale: ['SFVec3f', [1, 1, 1]],
		scaleOrientation: ['SFRotation', [0, 0, 1, 0]],
		translation: ['SFVec3f', [0, 0, 0]],
	},
});
