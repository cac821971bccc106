// TriangleFanSet (19775-1, 11.4): fans of fanCount consecutive coordinates each, around their first. See ./triangleSets.js for colours, normals and problems.
import TriangleFanSetType from '../../../core/nodes/Rendering/TriangleFanSet.js';
import { countedTriangles, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(TriangleFanSetType, countedTriangles('fan', 'fanCount'));
