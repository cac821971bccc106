// Cylinder (Geometry3D component): A cylinder along y, centred at the origin.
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
		top: ['SFBool', true],
	},
});
