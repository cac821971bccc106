// Collision (Navigation component): Groups children for collision detection (built as a group; the proxy is not drawn).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Collision', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		children: ['MFNode'],
		bboxCenter: ['SFVec3f', [0, 0, 0]],
		bboxSize: ['SFVec3f', [-1, -1, -1]],
		visible: ['SFBool', true],
		bboxDisplay: ['SFBool', false],
		// X3DOM's bounding-box display
		bboxMargin: ['SFFloat', 0.01],
		bboxColor: ['SFColor', [1, 1, 0]],
		enabled: ['SFBool', true],
		proxy: ['SFNode'],
	},
});
