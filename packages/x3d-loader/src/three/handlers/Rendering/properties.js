// Coordinate, CoordinateDouble, Color, ColorRGBA, Normal: read by the geometry
// nodes, they build nothing themselves. Coordinate.point and Normal.vector are
// animated as morph targets of the geometries that use them.
import {
	Color,
	ColorRGBA,
	Coordinate,
	CoordinateDouble,
	Normal,
} from '../../../core/nodes/Rendering/index.js';

export const renderingPropertyHandlers = [
	{
		type: Coordinate,
		targets: {
			point: (node, context, animation) =>
				animation.morphTargets(node, context, 'point', 'position'),
		},
	},
	{ type: CoordinateDouble },
	{ type: Color },
	{ type: ColorRGBA },
	{
		type: Normal,
		targets: {
			vector: (node, context, animation) =>
				animation.morphTargets(node, context, 'vector', 'normal'),
		},
	},
];
