// Anchor (Networking component): Groups children that link to a URL (built as a group; the link is kept in userData).
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Anchor', {
	component: 'Networking',
	containerField: 'children',
	fields: {
		...groupingFields,
		description: ['SFString', ''],
		parameter: ['MFString'],
		url: ['MFString'],
		autoRefresh: ['SFTime', 0],
		autoRefreshTimeLimit: ['SFTime', 3600],
	},
});
