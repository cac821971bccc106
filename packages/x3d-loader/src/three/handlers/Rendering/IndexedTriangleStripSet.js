// IndexedTriangleStripSet (19775-1, 11.4): strips of index values, -1 separated. See ./triangleSets.js for colours, normals and problems.
import IndexedTriangleStripSetType from '../../../core/nodes/Rendering/IndexedTriangleStripSet.js';
import { indexedRuns, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(IndexedTriangleStripSetType, indexedRuns('strip'));
