// PositionInterpolator (Interpolation component): Linear interpolation of SFVec3f values.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PositionInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFVec3f'],
	},
});
