// TriangleFanSet (Rendering component): Triangle fans given by vertex counts.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('TriangleFanSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		fanCount: ['MFInt32'],
	},
});
