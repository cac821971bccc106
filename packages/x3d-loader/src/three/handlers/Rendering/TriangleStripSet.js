// TriangleStripSet (19775-1, 11.4): strips of stripCount consecutive coordinates each. See ./triangleSets.js for colours, normals and problems.
import TriangleStripSetType from '../../../core/nodes/Rendering/TriangleStripSet.js';
import { countedTriangles, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(TriangleStripSetType, countedTriangles('strip', 'stripCount'));
