// PointProperties (Shape component): Point size, attenuation and colour mode of a point geometry (X3D 4.0, 12.4.7; colorMode from the draft).
import { defineNode } from '../../node.js';

/**
 * The draft's `pointSizeAttenuation` (an MFFloat) as `attenuation`: its first three
 * values, missing ones from attenuation's default (docs/design.md, PointProperties).
 */
function draftAttenuation(values, fallback, report) {
	if (values.length > 3) report(`${values.length} numbers; attenuation takes the first 3`);
	return [0, 1, 2].map((i) => (i < values.length ? values[i] : fallback[i]));
}

export default /* @__PURE__ */ defineNode('PointProperties', {
	component: 'Shape',
	containerField: 'pointProperties',
	fields: {
		attenuation: ['SFVec3f', [1, 0, 0]],
		pointSizeMaxValue: ['SFFloat', 1],
		pointSizeMinValue: ['SFFloat', 1],
		pointSizeScaleFactor: ['SFFloat', 1],
		colorMode: ['SFString', 'TEXTURE_AND_POINT_COLOR'],
	},
	// Resolved once, where the attributes are parsed: the three.js layer and the
	// material see `attenuation` only.
	aliases: {
		pointSizeAttenuation: { field: 'attenuation', type: 'MFFloat', convert: draftAttenuation },
	},
});
