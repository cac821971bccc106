// Transform (Grouping component): Groups children in a local coordinate system: T·C·R·SR·S·-SR·-C.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Transform', {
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
		center: ['SFVec3f', [0, 0, 0]],
		rotation: ['SFRotation', [0, 0, 1, 0]],
		scale: ['SFVec3f', [1, 1, 1]],
		scaleOrientation: ['SFRotation', [0, 0, 1, 0]],
		translation: ['SFVec3f', [0, 0, 0]],
	},
});
