// The Rendering component's node types.
import Coordinate from './Coordinate.js';
import CoordinateDouble from './CoordinateDouble.js';
import Color from './Color.js';
import ColorRGBA from './ColorRGBA.js';
import Normal from './Normal.js';
import PointSet from './PointSet.js';
import IndexedLineSet from './IndexedLineSet.js';
import LineSet from './LineSet.js';
import IndexedTriangleSet from './IndexedTriangleSet.js';
import TriangleSet from './TriangleSet.js';
import IndexedTriangleStripSet from './IndexedTriangleStripSet.js';
import IndexedTriangleFanSet from './IndexedTriangleFanSet.js';
import TriangleStripSet from './TriangleStripSet.js';
import TriangleFanSet from './TriangleFanSet.js';

export {
	Coordinate,
	CoordinateDouble,
	Color,
	ColorRGBA,
	Normal,
	PointSet,
	IndexedLineSet,
	LineSet,
	IndexedTriangleSet,
	TriangleSet,
	IndexedTriangleStripSet,
	IndexedTriangleFanSet,
	TriangleStripSet,
	TriangleFanSet,
};
export const renderingNodes = [
	Coordinate,
	CoordinateDouble,
	Color,
	ColorRGBA,
	Normal,
	PointSet,
	IndexedLineSet,
	LineSet,
	IndexedTriangleSet,
	TriangleSet,
	IndexedTriangleStripSet,
	IndexedTriangleFanSet,
	TriangleStripSet,
	TriangleFanSet,
];
