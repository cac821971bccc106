// x3d-pack: LAS/LAZ/COPC, PLY and XYZ point clouds (or points in memory) to
// point-octree X3D (docs/point-octree.md), streamable by X3DLoader.
export { pack } from './pack.js';
export { openInput } from './inputs/open.js';
export { InputError } from './inputs/errors.js';
