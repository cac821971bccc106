// Cone (Geometry3D component): A cone along y, centred at the origin (subdivision is X3DOM's).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Cone', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		bottom: ['SFBool', true],
		bottomRadius: ['SFFloat', 1],
		height: ['SFFloat', 2],
		side: ['SFBool', true],
		solid: ['SFBool', true],
		subdivision: ['SFFloat', 32], // X3DOM: segments around the axis
	},
});
