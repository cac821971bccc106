// LineProperties (Shape component): Line type and width of a line geometry.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('LineProperties', {
	component: 'Shape',
	containerField: 'lineProperties',
	fields: {
		applied: ['SFBool', true],
		linetype: ['SFInt32', 1],
		linewidthScaleFactor: ['SFFloat', 0],
	},
});
