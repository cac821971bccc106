// Navigation component: viewpoints (cameras) and NavigationInfo. Billboard and
// Collision, which group children, are in ./grouping.js.
import NavigationInfoHandler from './NavigationInfo.js';
import OrthoViewpointHandler from './OrthoViewpoint.js';
import ViewpointHandler from './Viewpoint.js';

// NavigationInfo first: its pass sorts the list the cameras' pass reads.
export const navigationHandlers = [NavigationInfoHandler, ViewpointHandler, OrthoViewpointHandler];
