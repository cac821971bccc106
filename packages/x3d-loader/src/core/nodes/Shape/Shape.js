// Shape (Shape component): A geometry with an appearance.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Shape', {
	component: 'Shape',
	containerField: 'children',
	fields: {
		appearance: ['SFNode'],
		geometry: ['SFNode'],
		bboxCenter: ['SFVec3f', [0, 0, 0]],
		bboxSize: ['SFVec3f', [-1, -1, -1]],
		visible: ['SFBool', true],
		bboxDisplay: ['SFBool', false],
		// X3DOM's bounding-box display
		bboxMargin: ['SFFloat', 0.01],
		bboxColor: ['SFColor', [1, 1, 0]],
		castShadow: ['SFBool', true],
	},
});
