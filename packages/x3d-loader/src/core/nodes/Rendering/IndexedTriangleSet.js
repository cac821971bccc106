// IndexedTriangleSet (Rendering component): Indexed triangles.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('IndexedTriangleSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		index: ['MFInt32'],
	},
});
