// NormalInterpolator (Interpolation component): Spherical interpolation of normal lists.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('NormalInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFVec3f'],
	},
});
