// PointLight (Lighting component): Light from a point in all directions.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PointLight', {
	component: 'Lighting',
	containerField: 'children',
	fields: {
		ambientIntensity: ['SFFloat', 0],
		color: ['SFColor', [1, 1, 1]],
		intensity: ['SFFloat', 1],
		on: ['SFBool', true],
		shadows: ['SFBool', false],
		shadowIntensity: ['SFFloat', 1],
		attenuation: ['SFVec3f', [1, 0, 0]],
		location: ['SFVec3f', [0, 0, 0]],
		radius: ['SFFloat', 100],
		global: ['SFBool', true],
	},
});
