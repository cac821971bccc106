// CoordinateInterpolator (Interpolation component): Linear interpolation of whole coordinate lists.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('CoordinateInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFVec3f'],
	},
});
