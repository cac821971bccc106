export { PointPropertiesMaterial } from './PointPropertiesMaterial.js';
export {
	COLOR_MODES,
	LIGHTING_MODES,
	SHAPES,
	DEPTH_MODES,
	VERTEX_COLOR_SPACES,
} from './features.js';
export { X3D_POINT_PROPERTIES, X3D_MATERIAL, X3D_UNLIT_MATERIAL } from './x3d.js';

export const REVISION = '0.1.0';
