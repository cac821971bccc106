// @pointprops/x3d-loader: the X3DLoader with every supported node type registered.
import { X3DLoaderBase } from './X3DLoader.js';
import * as handlers from './handlers.js';

/** Every handler, once (some groups are also offered in parts, e.g. pointSetHandlers). */
export const allHandlers = [...new Set(Object.values(handlers).flat())];

/**
 * Loads X3D scenes into three.js: X3D XML (`.x3d`, optionally gzipped) and X3D
 * inside HTML/XHTML pages as X3DOM writes them.
 *
 * ```js
 * import { X3DLoader } from '@pointprops/x3d-loader';
 * const { scene, cameras, animations, warnings } = await new X3DLoader().loadAsync('scene.x3d');
 * ```
 *
 * Supported nodes (by component; `loader.handlers` has the live list):
 * - Core: Metadata{Boolean,Double,Float,Integer,String,Set} (in userData), WorldInfo
 * - Grouping: Group, Transform, Switch, StaticGroup; Networking: Inline, Anchor
 * - Navigation: Viewpoint, OrthoViewpoint, NavigationInfo, LOD, Billboard, Collision
 * - Shape: Shape, Appearance, Material, UnlitMaterial, PhysicalMaterial,
 *   TwoSidedMaterial, PointProperties, LineProperties, FillProperties
 * - Texturing: ImageTexture, PixelTexture, TextureTransform, TextureCoordinate, TextureProperties
 * - Rendering: Coordinate, CoordinateDouble, Color, ColorRGBA, Normal, PointSet,
 *   IndexedLineSet, LineSet, (Indexed)TriangleSet, (Indexed)TriangleStripSet, (Indexed)TriangleFanSet
 * - Geometry3D: Box, Sphere, Cone, Cylinder, IndexedFaceSet, ElevationGrid
 * - Text: Text, FontStyle (bundled fonts for SERIF, SANS, TYPEWRITER, loaded on demand; the `fonts` option for others)
 * - Lighting: DirectionalLight, PointLight, SpotLight; EnvironmentalEffects: Background, Fog
 * - Time and Interpolation: TimeSensor, Position/Position2D/Orientation/Scalar/Color/
 *   Coordinate/NormalInterpolator, and ROUTE
 * - X3DOM: BinaryGeometry
 * Scripts and sensors are never executed; other nodes are skipped with a warning.
 */
export class X3DLoader extends X3DLoaderBase {
	constructor(manager) {
		super(manager);
		this.register(allHandlers);
	}
}

export { X3DLoaderBase } from './X3DLoader.js';
export { BuildContext } from './three/BuildContext.js';
export { X3DLOD } from './three/X3DLOD.js';
export { computeStats } from './three/stats.js';
export { colorFromX3D, linearColors, srgbToLinear } from './three/color.js';
export { applyViewpointAspect } from './three/handlers/Navigation/Viewpoint.js';
export { playX3DAnimations } from './three/animation/play.js';
export * from './handlers.js';
export {
	parseX3D,
	NodeRegistry,
	NodeType,
	X3DNode,
	defineNode,
	Diagnostics,
	X3DLoadError,
	formatDiagnostic,
} from './core/index.js';
