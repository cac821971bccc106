// OrientationInterpolator (Interpolation component): Spherical interpolation of rotations.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('OrientationInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFRotation'),
	},
});
