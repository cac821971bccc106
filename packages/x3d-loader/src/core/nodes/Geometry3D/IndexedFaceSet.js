// IndexedFaceSet (Geometry3D component): Polygons given by indices, -1 separated.
import { defineNode } from '../../node.js';
import { composedGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('IndexedFaceSet', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		...composedGeometryFields,
		colorIndex: ['MFInt32'],
		convex: ['SFBool', true],
		coordIndex: ['MFInt32'],
		creaseAngle: ['SFFloat', 0, '[0,∞)'],
		normalIndex: ['MFInt32'],
		texCoordIndex: ['MFInt32'],
	},
});
