export { PointPropertiesMaterial } from './PointPropertiesMaterial.js';
export {
	COLOR_MODES,
	LIGHTING_MODES,
	SHAPES,
	DEPTH_MODES,
	VERTEX_COLOR_SPACES,
} from './features.js';
export { X3D_POINT_PROPERTIES, X3D_MATERIAL, X3D_UNLIT_MATERIAL, x3dPointLighting } from './x3d.js';
export {
	ClassificationPalette,
	COLOR_BY,
	GRADIENT_NAMES,
	resolveGradient,
} from './attribute-colors.js';
export { ASPRS_CLASSES, GRADIENTS, className, defaultClassColor } from './palettes.js';
export { PointCloudClipping, CLIP_MODES, boxPlanes } from './clipping.js';
export { PointPicker } from './picking/PointPicker.js';
export { EyeDomeLighting } from './edl/EyeDomeLighting.js';
export { EDLPass } from './edl/EDLPass.js';

export const REVISION = '0.1.0';
