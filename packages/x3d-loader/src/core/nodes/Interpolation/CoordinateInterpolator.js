// CoordinateInterpolator (Interpolation component): Linear interpolation of whole coordinate lists.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('CoordinateInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFVec3f'),
	},
});
