// Inline (Networking component): Includes the scene of another X3D file.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Inline', {
	component: 'Networking',
	containerField: 'children',
	fields: {
		bboxCenter: ['SFVec3f', [0, 0, 0]],
		bboxSize: ['SFVec3f', [-1, -1, -1]],
		visible: ['SFBool', true],
		bboxDisplay: ['SFBool', false],
		// X3DOM's bounding-box display
		bboxMargin: ['SFFloat', 0.01],
		bboxColor: ['SFColor', [1, 1, 0]],
		url: ['MFString'],
		load: ['SFBool', true],
		global: ['SFBool', false],
		description: ['SFString', ''],
		autoRefresh: ['SFTime', 0],
		autoRefreshTimeLimit: ['SFTime', 3600],
		// X3DOM
		nameSpaceName: ['SFString', ''],
		mapDEFToID: ['SFBool', false],
	},
});
