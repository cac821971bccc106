// PositionInterpolator2D (Interpolation component): Linear interpolation of SFVec2f values.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PositionInterpolator2D', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFVec2f'],
	},
});
