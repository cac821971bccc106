// Collision (Navigation component): Groups children for collision detection (built as a group; the proxy is not drawn).
import { defineNode } from '../../node.js';
import { groupingFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('Collision', {
	component: 'Navigation',
	containerField: 'children',
	fields: {
		...groupingFields,
		enabled: ['SFBool', true],
		proxy: ['SFNode'],
	},
});
