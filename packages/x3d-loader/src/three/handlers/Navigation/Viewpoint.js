// Viewpoint → PerspectiveCamera, placed where the Viewpoint is in the scene graph
// (so its parent Transforms, and their animations, move it). X3D's fieldOfView
// spans the smaller side of the viewport, three.js's fov the height:
// applyViewpointAspect converts for a viewport's aspect.
import { PerspectiveCamera } from 'three';
import ViewpointType from '../../../core/nodes/Navigation/Viewpoint.js';
import { applyViewpointAspect } from './aspect.js';
import {
	finishCameras,
	placeCamera,
	registerCamera,
	viewpointTargets,
	viewpointUserData,
} from './cameras.js';

export { applyViewpointAspect };

function build(node, context) {
	// fieldOfView is in (0, π): its declared range, checked where it is parsed.
	const fieldOfView = node.fields.fieldOfView;
	const camera = new PerspectiveCamera();
	camera.userData.x3d = { fieldOfView, ...viewpointUserData(node) };
	placeCamera(camera, node);
	applyViewpointAspect(camera, 1);
	registerCamera(camera, node, context);
	return camera;
}

export default { type: ViewpointType, build, afterBuild: finishCameras, targets: viewpointTargets };
