// PointProperties (X3D 4.0, 12.4.7): read where the points' material is made
// (../../materials.js, the PointProperties material); its size fields animate
// that material's uniforms of the same names.
import PointPropertiesType from '../../../core/nodes/Shape/PointProperties.js';

/** @type {import('../../../../types/index.js').AnimationTarget} */
const uniform = (node, context, { pointMaterialChannels }, field) =>
	pointMaterialChannels(node, context, field);

export default {
	type: PointPropertiesType,
	targets: {
		pointSizeScaleFactor: uniform,
		pointSizeMinValue: uniform,
		pointSizeMaxValue: uniform,
		attenuation: uniform,
	},
};
