// Cylinder (Geometry3D component): A cylinder along y, centred at the origin (subdivision is X3DOM's).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Cylinder', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		bottom: ['SFBool', true],
		height: ['SFFloat', 2],
		radius: ['SFFloat', 1],
		side: ['SFBool', true],
		solid: ['SFBool', true],
		subdivision: ['SFFloat', 32], // X3DOM: segments around the axis
		top: ['SFBool', true],
	},
});
