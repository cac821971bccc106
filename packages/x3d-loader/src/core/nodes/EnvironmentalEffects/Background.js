// Background (EnvironmentalEffects component): Sky and ground colours behind the scene.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Background', {
	component: 'EnvironmentalEffects',
	containerField: 'children',
	fields: {
		groundAngle: ['MFFloat'],
		groundColor: ['MFColor'],
		skyAngle: ['MFFloat'],
		skyColor: ['MFColor', [0, 0, 0]],
		transparency: ['SFFloat', 0],
		backUrl: ['MFString'],
		bottomUrl: ['MFString'],
		frontUrl: ['MFString'],
		leftUrl: ['MFString'],
		rightUrl: ['MFString'],
		topUrl: ['MFString'],
	},
});
