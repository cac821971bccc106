// Coordinate, CoordinateDouble, Color, ColorRGBA, Normal: read by the geometry
// nodes, they build nothing themselves.
import {
	Color,
	ColorRGBA,
	Coordinate,
	CoordinateDouble,
	Normal,
} from '../../../core/nodes/Rendering/index.js';

export const renderingPropertyHandlers = [
	{ type: Coordinate },
	{ type: CoordinateDouble },
	{ type: Color },
	{ type: ColorRGBA },
	{ type: Normal },
];
