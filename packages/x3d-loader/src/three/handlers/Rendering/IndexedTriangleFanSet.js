// IndexedTriangleFanSet (19775-1, 11.4): fans of index values, -1 separated, around their first. See ./triangleSets.js for colours, normals and problems.
import IndexedTriangleFanSetType from '../../../core/nodes/Rendering/IndexedTriangleFanSet.js';
import { indexedRuns, triangleSetHandler } from './triangleSets.js';

export default triangleSetHandler(IndexedTriangleFanSetType, indexedRuns('fan'));
