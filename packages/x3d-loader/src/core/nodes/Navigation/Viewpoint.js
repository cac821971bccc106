// Viewpoint (Navigation component): A perspective camera; fieldOfView spans the smaller side of the viewport.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Viewpoint', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		centerOfRotation: ['SFVec3f', [0, 0, 0]],
		description: ['SFString', ''],
		fieldOfView: ['SFFloat', Math.PI / 4],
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
