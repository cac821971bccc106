// TriangleStripSet (Rendering component): Triangle strips given by vertex counts.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('TriangleStripSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		stripCount: ['MFInt32'],
	},
});
