// Normal (Rendering component): Normal vectors.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Normal', {
	component: 'Rendering',
	containerField: 'normal',
	fields: {
		vector: ['MFVec3f'],
	},
});
