// DirectionalLight (Lighting component): Parallel light along direction.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('DirectionalLight', {
	component: 'Lighting',
	containerField: 'children',
	fields: {
		ambientIntensity: ['SFFloat', 0],
		color: ['SFColor', [1, 1, 1]],
		intensity: ['SFFloat', 1],
		on: ['SFBool', true],
		shadows: ['SFBool', false],
		shadowIntensity: ['SFFloat', 1],
		direction: ['SFVec3f', [0, 0, -1]],
		global: ['SFBool', false],
	},
});
