// Rendering component: the property nodes (read by the geometries) and the point, line and triangle sets.
import {
	Color,
	ColorRGBA,
	Coordinate,
	CoordinateDouble,
	Normal,
} from '../../../core/nodes/Rendering/index.js';
import PointSetHandler from './PointSet.js';

/** Coordinate, Color, Normal…: read by geometry nodes. */
export const renderingPropertyHandlers = [
	{ type: Coordinate },
	{ type: CoordinateDouble },
	{ type: Color },
	{ type: ColorRGBA },
	{ type: Normal },
];

export const renderingHandlers = [...renderingPropertyHandlers, PointSetHandler];
