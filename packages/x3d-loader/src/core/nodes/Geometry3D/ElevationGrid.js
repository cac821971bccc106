// ElevationGrid (Geometry3D component): A height field on a regular grid in the xz plane.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('ElevationGrid', {
	component: 'Geometry3D',
	containerField: 'geometry',
	fields: {
		attrib: ['MFNode'],
		color: ['SFNode'],
		fogCoord: ['SFNode'],
		normal: ['SFNode'],
		texCoord: ['SFNode'],
		ccw: ['SFBool', true],
		colorPerVertex: ['SFBool', true],
		creaseAngle: ['SFFloat', 0, '[0,∞)'],
		height: ['MFFloat'],
		normalPerVertex: ['SFBool', true],
		solid: ['SFBool', true],
		xDimension: ['SFInt32', 0, '[0,∞)'],
		xSpacing: ['SFFloat', 1],
		zDimension: ['SFInt32', 0, '[0,∞)'],
		zSpacing: ['SFFloat', 1],
	},
});
