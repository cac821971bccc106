// IndexedTriangleFanSet (Rendering component): Indexed triangle fans, -1 separated.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('IndexedTriangleFanSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		index: ['MFInt32'],
	},
});
