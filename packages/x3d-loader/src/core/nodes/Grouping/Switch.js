// Switch (Grouping component): Shows at most one child, whichChoice (X3D 3 called the children "choice").
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Switch', {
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
		whichChoice: ['SFInt32', -1],
	},
	aliases: { choice: 'children' },
});
