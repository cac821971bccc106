// ScalarInterpolator (Interpolation component): Linear interpolation of SFFloat values.
import { defineNode } from '../../node.js';
import { interpolatorFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('ScalarInterpolator', {
	component: 'Interpolation',
	containerField: 'children',
	fields: {
		...interpolatorFields('MFFloat'),
	},
});
