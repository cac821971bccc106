// Every node type the loader declares, by X3D component.
export * from './Core/index.js';
export * from './Grouping/index.js';
export * from './Networking/index.js';
export * from './Navigation/index.js';
export * from './Shape/index.js';
export * from './Texturing/index.js';
export * from './Rendering/index.js';
export * from './Geometry3D/index.js';
export * from './Text/index.js';
export * from './Lighting/index.js';
export * from './EnvironmentalEffects/index.js';
export * from './Time/index.js';
export * from './Interpolation/index.js';
export * from './X3DOM/index.js';

import { coreNodes } from './Core/index.js';
import { groupingNodes } from './Grouping/index.js';
import { networkingNodes } from './Networking/index.js';
import { navigationNodes } from './Navigation/index.js';
import { shapeNodes } from './Shape/index.js';
import { texturingNodes } from './Texturing/index.js';
import { renderingNodes } from './Rendering/index.js';
import { geometry3DNodes } from './Geometry3D/index.js';
import { textNodes } from './Text/index.js';
import { lightingNodes } from './Lighting/index.js';
import { environmentalEffectsNodes } from './EnvironmentalEffects/index.js';
import { timeNodes } from './Time/index.js';
import { interpolationNodes } from './Interpolation/index.js';
import { x3domNodes } from './X3DOM/index.js';

export const allNodeTypes = [
	...coreNodes,
	...groupingNodes,
	...networkingNodes,
	...navigationNodes,
	...shapeNodes,
	...texturingNodes,
	...renderingNodes,
	...geometry3DNodes,
	...textNodes,
	...lightingNodes,
	...environmentalEffectsNodes,
	...timeNodes,
	...interpolationNodes,
	...x3domNodes,
];
