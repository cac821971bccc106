// Rendering component: the property nodes (read by the geometries) and the point, line and triangle sets.
import { renderingPropertyHandlers } from './properties.js';
import PointSetHandler from './PointSet.js';
import IndexedLineSetHandler from './IndexedLineSet.js';
import LineSetHandler from './LineSet.js';
import TriangleSetHandler from './TriangleSet.js';
import IndexedTriangleSetHandler from './IndexedTriangleSet.js';
import TriangleStripSetHandler from './TriangleStripSet.js';
import IndexedTriangleStripSetHandler from './IndexedTriangleStripSet.js';
import TriangleFanSetHandler from './TriangleFanSet.js';
import IndexedTriangleFanSetHandler from './IndexedTriangleFanSet.js';

export { renderingPropertyHandlers };

/** PointSet and the nodes it reads. */
export const pointSetHandlers = [...renderingPropertyHandlers, PointSetHandler];

export const lineSetHandlers = [IndexedLineSetHandler, LineSetHandler];

export const triangleSetHandlers = [
	TriangleSetHandler,
	IndexedTriangleSetHandler,
	TriangleStripSetHandler,
	IndexedTriangleStripSetHandler,
	TriangleFanSetHandler,
	IndexedTriangleFanSetHandler,
];

export const renderingHandlers = [...pointSetHandlers, ...lineSetHandlers, ...triangleSetHandlers];
