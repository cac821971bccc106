// LineSet (Rendering component): Polylines given by vertex counts.
import { defineNode } from '../../node.js';
import { coordinateGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('LineSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...coordinateGeometryFields,
		vertexCount: ['MFInt32'],
	},
});
