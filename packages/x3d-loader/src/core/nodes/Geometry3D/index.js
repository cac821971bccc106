// The Geometry3D component's node types.
import Box from './Box.js';
import Cone from './Cone.js';
import Cylinder from './Cylinder.js';
import Sphere from './Sphere.js';
import IndexedFaceSet from './IndexedFaceSet.js';
import ElevationGrid from './ElevationGrid.js';

export { Box, Cone, Cylinder, Sphere, IndexedFaceSet, ElevationGrid };
export const geometry3DNodes = [Box, Cone, Cylinder, Sphere, IndexedFaceSet, ElevationGrid];
