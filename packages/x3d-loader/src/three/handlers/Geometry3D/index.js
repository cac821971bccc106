// Geometry3D component: Box, Sphere, Cone, Cylinder, IndexedFaceSet, ElevationGrid.
import BoxHandler from './Box.js';
import ConeHandler from './Cone.js';
import CylinderHandler from './Cylinder.js';
import ElevationGridHandler from './ElevationGrid.js';
import IndexedFaceSetHandler from './IndexedFaceSet.js';
import SphereHandler from './Sphere.js';

export const geometry3DHandlers = [
	BoxHandler,
	SphereHandler,
	ConeHandler,
	CylinderHandler,
	IndexedFaceSetHandler,
	ElevationGridHandler,
];
