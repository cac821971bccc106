// IndexedLineSet (Rendering component): Polylines given by indices, -1 separated.
import { defineNode } from '../../node.js';
import { coordinateGeometryFields } from '../abstract.js';

export default /* @__PURE__ */ defineNode('IndexedLineSet', {
	component: 'Rendering',
	containerField: 'geometry',
	fields: {
		...coordinateGeometryFields,
		colorIndex: ['MFInt32'],
		colorPerVertex: ['SFBool', true],
		coordIndex: ['MFInt32'],
	},
});
