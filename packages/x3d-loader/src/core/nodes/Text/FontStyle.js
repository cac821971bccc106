// FontStyle (Text component, 19775-1 15.4.1): font, size, spacing, direction and
// justification of a Text node (X3DOM's `quality` is read and has no effect here).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('FontStyle', {
	component: 'Text',
	containerField: 'fontStyle',
	fields: {
		family: ['MFString', ['SERIF']], // SERIF, SANS, TYPEWRITER or a font name; the first known is used
		horizontal: ['SFBool', true],
		justify: ['MFString', ['BEGIN']], // [major, minor]: BEGIN, FIRST, MIDDLE, END
		language: ['SFString', ''],
		leftToRight: ['SFBool', true],
		size: ['SFFloat', 1], // (0,∞): the em height in local units
		spacing: ['SFFloat', 1], // [0,∞): baseline distance = size · spacing
		style: ['SFString', 'PLAIN'], // PLAIN, BOLD, ITALIC, BOLDITALIC
		topToBottom: ['SFBool', true],
		quality: ['SFFloat', 2], // X3DOM: texture resolution of its canvas text
	},
});
