// NormalInterpolator (Interpolation component): Spherical interpolation of normal lists.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('NormalInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFVec3f'),
	},
});
