// The Navigation component's node types.
import Viewpoint from './Viewpoint.js';
import OrthoViewpoint from './OrthoViewpoint.js';
import NavigationInfo from './NavigationInfo.js';
import Billboard from './Billboard.js';
import Collision from './Collision.js';

export { Viewpoint, OrthoViewpoint, NavigationInfo, Billboard, Collision };
export const navigationNodes = [Viewpoint, OrthoViewpoint, NavigationInfo, Billboard, Collision];
