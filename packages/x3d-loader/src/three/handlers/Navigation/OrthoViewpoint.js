// OrthoViewpoint → OrthographicCamera. fieldOfView is minX minY maxX maxY in the
// camera's plane; like Viewpoint's, it spans the viewport's smaller side
// (applyViewpointAspect in ./Viewpoint.js).
import { OrthographicCamera } from 'three';
import OrthoViewpointType from '../../../core/nodes/Navigation/OrthoViewpoint.js';
import {
	finishCameras,
	placeCamera,
	registerCamera,
	viewpointTargets,
	viewpointUserData,
} from './cameras.js';
import { applyViewpointAspect } from './aspect.js';

function build(node, context) {
	let fieldOfView = Array.from(node.fields.fieldOfView);
	if (
		fieldOfView.length !== 4 ||
		!(fieldOfView[2] > fieldOfView[0] && fieldOfView[3] > fieldOfView[1])
	) {
		context.warn(node, `fieldOfView needs minX minY maxX maxY with max > min; -1 -1 1 1 used`, {
			field: 'fieldOfView',
		});
		fieldOfView = [-1, -1, 1, 1];
	}
	const camera = new OrthographicCamera();
	camera.userData.x3d = { fieldOfView, ...viewpointUserData(node) };
	placeCamera(camera, node);
	applyViewpointAspect(camera, 1);
	registerCamera(camera, node, context);
	return camera;
}

export default {
	type: OrthoViewpointType,
	build,
	afterBuild: finishCameras,
	targets: viewpointTargets,
};
