// FillProperties (Shape component): Fill and hatching of polygons (hatching is not drawn).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('FillProperties', {
	component: 'Shape',
	containerField: 'fillProperties',
	fields: {
		filled: ['SFBool', true],
		hatchColor: ['SFColor', [1, 1, 1]],
		hatched: ['SFBool', true],
		hatchStyle: ['SFInt32', 1],
	},
});
