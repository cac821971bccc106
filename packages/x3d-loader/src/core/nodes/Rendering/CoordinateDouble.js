// CoordinateDouble (Rendering component): 3D coordinates, double precision (kept precise: see the loader's doc).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('CoordinateDouble', {
	component: 'Rendering',
	containerField: 'coord',
	fields: {
		point: ['MFVec3d'],
	},
});
