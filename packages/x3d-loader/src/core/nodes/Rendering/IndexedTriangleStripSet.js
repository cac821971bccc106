// IndexedTriangleStripSet (Rendering component): Indexed triangle strips, -1 separated.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('IndexedTriangleStripSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		index: ['MFInt32'],
	},
});
