// OrientationInterpolator (Interpolation component): Spherical interpolation of rotations.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('OrientationInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFRotation'],
	},
});
