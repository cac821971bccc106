// IndexedFaceSet (Geometry3D component): Polygons given by indices, -1 separated.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('IndexedFaceSet', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		coord: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
		texCoord: ['SFNode'],
		ccw: ['SFBool', true],
		colorPerVertex: ['SFBool', true],
		normalPerVertex: ['SFBool', true],
		solid: ['SFBool', true],
		colorIndex: ['MFInt32'],
		convex: ['SFBool', true],
		coordIndex: ['MFInt32'],
		creaseAngle: ['SFFloat', 0],
		normalIndex: ['MFInt32'],
		texCoordIndex: ['MFInt32'],
	},
});
