// Node handlers by X3D component. Register only the components a scene needs
// (see ./points.js), or all of them (./index.js).
export { coreHandlers } from './three/handlers/Core/index.js';
export { groupingHandlers } from './three/handlers/Grouping/index.js';
export { networkingHandlers } from './three/handlers/Networking/index.js';
export { navigationGroupHandlers } from './three/handlers/Navigation/grouping.js';
export { shapeHandlers } from './three/handlers/Shape/index.js';
export { texturingHandlers } from './three/handlers/Texturing/index.js';
export {
	renderingHandlers,
	renderingPropertyHandlers,
	pointSetHandlers,
	lineSetHandlers,
	triangleSetHandlers,
} from './three/handlers/Rendering/index.js';
export { geometry3DHandlers } from './three/handlers/Geometry3D/index.js';
export { textHandlers } from './three/handlers/Text/index.js';
export { x3domHandlers } from './three/handlers/X3DOM/index.js';
export { navigationHandlers } from './three/handlers/Navigation/index.js';
export { lightingHandlers } from './three/handlers/Lighting/index.js';
export { environmentHandlers } from './three/handlers/EnvironmentalEffects/index.js';
export { animationHandlers } from './three/handlers/Time/index.js';
