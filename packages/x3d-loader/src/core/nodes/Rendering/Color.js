// Color (Rendering component): RGB colours (sRGB).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('Color', {
	component: 'Rendering',
	containerField: 'color',
	fields: {
		color: ['MFColor'],
	},
});
