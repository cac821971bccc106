// The Navigation component's node types.
import Viewpoint from './Viewpoint.js';
import OrthoViewpoint from './OrthoViewpoint.js';
import NavigationInfo from './NavigationInfo.js';
import Billboard from './Billboard.js';
import Collision from './Collision.js';
import LOD from './LOD.js';

export { Viewpoint, OrthoViewpoint, NavigationInfo, Billboard, Collision, LOD };
export const navigationNodes = [
	Viewpoint,
	OrthoViewpoint,
	NavigationInfo,
	Billboard,
	Collision,
	LOD,
];
