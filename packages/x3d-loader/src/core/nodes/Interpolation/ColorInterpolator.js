// ColorInterpolator (Interpolation component): Interpolation of colours.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('ColorInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFColor'),
	},
});
