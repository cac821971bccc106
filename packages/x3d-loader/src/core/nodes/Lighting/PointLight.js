// PointLight (Lighting component): Light from a point in all directions.
import { defineNode } from '../../node.js';
import { lightFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('PointLight', {
	component: 'Lighting',
	containerField: 'children',
	fields: {
		...lightFields,
		attenuation: ['SFVec3f', [1, 0, 0]],
		location: ['SFVec3f', [0, 0, 0]],
		radius: ['SFFloat', 100],
		global: ['SFBool', true],
	},
});
