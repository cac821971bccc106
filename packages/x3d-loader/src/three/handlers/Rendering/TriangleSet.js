// TriangleSet (19775-1, 11.4): triangles of three consecutive coordinates. See ./triangleSets.js for colours, normals and problems.
import TriangleSetType from '../../../core/nodes/Rendering/TriangleSet.js';
import { sequentialTriangles, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(TriangleSetType, sequentialTriangles);
