// Fog (EnvironmentalEffects component): Fog: LINEAR or EXPONENTIAL up to visibilityRange.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Fog', {
	component: 'EnvironmentalEffects',
	containerField: 'children',
	fields: {
		color: ['SFColor', [1, 1, 1]],
		fogType: ['SFString', 'LINEAR'],
		visibilityRange: ['SFFloat', 0],
	},
});
