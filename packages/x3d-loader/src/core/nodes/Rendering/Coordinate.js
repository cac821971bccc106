// Coordinate (Rendering component): 3D coordinates, single precision.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Coordinate', {
	component: 'Rendering',
	containerField: 'coord',
	fields: {
		point: ['MFVec3f'],
	},
});
