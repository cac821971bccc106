// ColorRGBA (Rendering component): RGBA colours (sRGB, linear alpha).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('ColorRGBA', {
	component: 'Rendering',
	containerField: 'color',
	fields: {
		color: ['MFColorRGBA'],
	},
});
