// PositionInterpolator (Interpolation component): Linear interpolation of SFVec3f values.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('PositionInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFVec3f'),
	},
});
