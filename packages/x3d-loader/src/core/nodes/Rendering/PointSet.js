// PointSet (Rendering component): Points, one per coordinate.
import { defineNode } from '../../node.js';
import { coordinateGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('PointSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...coordinateGeometryFields,
	},
});
