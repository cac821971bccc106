// @pointprops/x3d-loader/points: a loader for point-cloud scenes only, so an app
// that shows point clouds does not bundle the mesh geometry, animation and
// environment handlers. Other nodes in a file are named in warnings and skipped.
// (Modules are imported one by one: an index that spreads arrays is not tree-shaken.)
import { X3DLoaderBase } from './X3DLoader.js';
import { coreHandlers } from './three/handlers/Core/index.js';
import { groupingHandlers } from './three/handlers/Grouping/index.js';
import { lightingHandlers } from './three/handlers/Lighting/index.js';
import { navigationHandlers } from './three/handlers/Navigation/index.js';
import { networkingHandlers } from './three/handlers/Networking/index.js';
import PointSetHandler from './three/handlers/Rendering/PointSet.js';
import { renderingPropertyHandlers } from './three/handlers/Rendering/properties.js';
import { shapeHandlers } from './three/handlers/Shape/index.js';
import { texturingHandlers } from './three/handlers/Texturing/index.js';
import { x3domHandlers } from './three/handlers/X3DOM/index.js';

export const pointHandlers = [
	...coreHandlers,
	...groupingHandlers,
	...networkingHandlers,
	...shapeHandlers,
	...texturingHandlers,
	...renderingPropertyHandlers,
	PointSetHandler,
	...x3domHandlers,
	...navigationHandlers,
	...lightingHandlers,
];

/**
 * PointSet and BinaryGeometry with PointProperties, in groups, Inlines,
 * Viewpoints and lights: what point-cloud scenes need.
 *
 * ```js
 * import { X3DPointsLoader } from '@pointprops/x3d-loader/points';
 * const { scene } = await new X3DPointsLoader().loadAsync('cloud.x3d');
 * ```
 */
export class X3DPointsLoader extends X3DLoaderBase {
	constructor(manager) {
		super(manager);
		this.register(pointHandlers);
	}
}

export { X3DLoaderBase } from './X3DLoader.js';
