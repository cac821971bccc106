// IndexedTriangleSet (19775-1, 11.4): triangles of three consecutive index values. See ./triangleSets.js for colours, normals and problems.
import IndexedTriangleSetType from '../../../core/nodes/Rendering/IndexedTriangleSet.js';
import { indexedTriangles, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(IndexedTriangleSetType, indexedTriangles);
