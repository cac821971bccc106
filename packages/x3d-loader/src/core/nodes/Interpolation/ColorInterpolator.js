// ColorInterpolator (Interpolation component): Interpolation of colours.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('ColorInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		key: ['MFFloat'],
		keyValue: ['MFColor'],
	},
});
