// PointProperties (Shape component): Point size, attenuation and colour mode of a point geometry (X3D 4.0, 12.4.7; pointSizeAttenuation and colorMode from the draft).
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('PointProperties', {
	component: 'Shape',
	containerField: 'pointProperties',
	fields: {
		attenuation: ['SFVec3f', [1, 0, 0]],
		pointSizeMaxValue: ['SFFloat', 1],
		pointSizeMinValue: ['SFFloat', 1],
		pointSizeScaleFactor: ['SFFloat', 1],
		pointSizeAttenuation: ['MFFloat'],
		colorMode: ['SFString', 'TEXTURE_AND_POINT_COLOR'],
	},
});
