// DirectionalLight (Lighting component): Parallel light along direction.
import { defineNode } from '../../node.js';
import { lightFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('DirectionalLight', {
	component: 'Lighting',
	containerField: 'children',
	fields: {
		...lightFields,
		direction: ['SFVec3f', [0, 0, -1]],
		global: ['SFBool', false],
	},
});
