// NavigationInfo (Navigation component): Navigation settings: headlight, speed, type.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('NavigationInfo', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		avatarSize: ['MFFloat', [0.25, 1.6, 0.75]],
		headlight: ['SFBool', true],
		speed: ['SFFloat', 1],
		transitionTime: ['SFTime', 1],
		transitionType: ['MFString', ['LINEAR']],
		type: ['MFString', ['EXAMINE', 'ANY']],
		visibilityLimit: ['SFFloat', 0],
	},
});
