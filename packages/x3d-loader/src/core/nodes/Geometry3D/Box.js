// Box (Geometry3D component): A box centred at the origin.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Box', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		size: ['SFVec3f', [2, 2, 2]],
		solid: ['SFBool', true],
	},
});
