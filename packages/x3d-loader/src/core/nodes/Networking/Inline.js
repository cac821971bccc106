// Inline (Networking component): Includes the scene of another X3D file.
import { defineNode } from '../../node.js';
import { boundedObjectFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Inline', {
	component: 'Networking',
	containerField: 'children',
	fields: {
		...boundedObjectFields,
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
