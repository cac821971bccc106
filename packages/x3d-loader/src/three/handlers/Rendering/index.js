// Rendering component: the property nodes (read by the geometries) and the point, line and triangle sets.
import {
	Color,
	ColorRGBA,
	Coordinate,
	CoordinateDouble,
	Normal,
} from '../../../core/nodes/Rendering/index.js';
import PointSetHandler from './PointSet.js';
import IndexedLineSetHandler from './IndexedLineSet.js';
import LineSetHandler from './LineSet.js';
import TriangleSetHandler from './TriangleSet.js';
import IndexedTriangleSetHandler from './IndexedTriangleSet.js';
import TriangleStripSetHandler from './TriangleStripSet.js';
import IndexedTriangleStripSetHandler from './IndexedTriangleStripSet.js';
import TriangleFanSetHandler from './TriangleFanSet.js';
import IndexedTriangleFanSetHandler from './IndexedTriangleFanSet.js';

/** Coordinate, Color, Normal…: read by geometry nodes. */
export const renderingPropertyHandlers = [
	{ type: Coordinate },
	{ type: CoordinateDouble },
	{ type: Color },
	{ type: ColorRGBA },
	{ type: Normal },
];

export const renderingHandlers = [
	...renderingPropertyHandlers,
	PointSetHandler,
	IndexedLineSetHandler,
	LineSetHandler,
	TriangleSetHandler,
	IndexedTriangleSetHandler,
	TriangleStripSetHandler,
	IndexedTriangleStripSetHandler,
	TriangleFanSetHandler,
	IndexedTriangleFanSetHandler,
];
