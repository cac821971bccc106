// TriangleSet (Rendering component): Triangles, three coordinates each.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('TriangleSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
	},
});
