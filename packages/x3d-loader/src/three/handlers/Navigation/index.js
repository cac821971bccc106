// Navigation component: viewpoints (cameras), NavigationInfo and LOD (in the
// points entry too: point octrees are LODs). Billboard and
// Collision, which group children, are in ./grouping.js.
import NavigationInfoHandler from './NavigationInfo.js';
import OrthoViewpointHandler from './OrthoViewpoint.js';
import ViewpointHandler from './Viewpoint.js';
import LODHandler from './LOD.js';

// NavigationInfo first: its pass sorts the list the cameras' pass reads.
export const navigationHandlers = [
	NavigationInfoHandler,
	ViewpointHandler,
	OrthoViewpointHandler,
	LODHandler,
];
