// Group (Grouping component): Groups children.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Group', {
	component: 'Grouping',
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
	},
});
