// Anchor (Networking component): Groups children that link to a URL (built as a group; the link is kept in userData).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Anchor', {
	component: 'Networking',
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
		description: ['SFString', ''],
		parameter: ['MFString'],
		url: ['MFString'],
		autoRefresh: ['SFTime', 0],
		autoRefreshTimeLimit: ['SFTime', 3600],
	},
});
