// Sphere (Geometry3D component): A sphere centred at the origin (subdivision is X3DOM's).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Sphere', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		radius: ['SFFloat', 1],
		solid: ['SFBool', true],
		subdivision: ['SFVec2f', [24, 24]],
	},
});
