// PositionInterpolator2D (Interpolation component): Linear interpolation of SFVec2f values.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('PositionInterpolator2D', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFVec2f'),
	},
});
