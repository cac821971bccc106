// OrthoViewpoint (Navigation component): An orthographic camera; fieldOfView is minX minY maxX maxY.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('OrthoViewpoint', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		centerOfRotation: ['SFVec3f', [0, 0, 0]],
		description: ['SFString', ''],
		fieldOfView: ['MFFloat', [-1, -1, 1, 1]],
		jump: ['SFBool', true],
		orientation: ['SFRotation', [0, 0, 1, 0]],
		position: ['SFVec3f', [0, 0, 10]],
		retainUserOffsets: ['SFBool', false],
		nearDistance: ['SFFloat', -1],
		farDistance: ['SFFloat', -1],
		viewAll: ['SFBool', false],
		navigationInfo: ['SFNode'],
	},
	aliases: { zNear: 'nearDistance', zFar: 'farDistance' },
});
