// Viewpoint → PerspectiveCamera, placed where the Viewpoint is in the scene graph
// (so its parent Transforms, and their animations, move it). X3D's fieldOfView
// spans the smaller side of the viewport, three.js's fov the height:
// applyViewpointAspect converts for a viewport's aspect.
import { MathUtils, PerspectiveCamera } from 'three';
import ViewpointType from '../../../core/nodes/Navigation/Viewpoint.js';
import { finishCameras, placeCamera, registerCamera, viewpointUserData } from './cameras.js';

const DEFAULT_FIELD_OF_VIEW = Math.PI / 4;

function build(node, context) {
	let fieldOfView = node.fields.fieldOfView;
	if (!(fieldOfView > 0 && fieldOfView < Math.PI)) {
		context.warn(node, `fieldOfView ${fieldOfView} is outside (0, π); π/4 used`, {
			field: 'fieldOfView',
		});
		fieldOfView = DEFAULT_FIELD_OF_VIEW;
	}
	const camera = new PerspectiveCamera();
	camera.userData.x3d = { fieldOfView, ...viewpointUserData(node) };
	placeCamera(camera, node);
	applyViewpointAspect(camera, 1);
	registerCamera(camera, node, context);
	return camera;
}

/**
 * Fits a camera built from a Viewpoint or OrthoViewpoint to a viewport's aspect
 * (width / height) the X3D way: the smaller side of the viewport spans
 * fieldOfView. Sets `camera.aspect` and the vertical `camera.fov` (degrees) of a
 * PerspectiveCamera, or left/right/top/bottom of an OrthographicCamera, and
 * updates the projection. Call it on resize, as you would set camera.aspect.
 * @template {import('three').PerspectiveCamera | import('three').OrthographicCamera} C
 * @param {C} camera
 * @param {number} aspect
 * @returns {C}
 */
export function applyViewpointAspect(camera, aspect) {
	const fieldOfView = camera.userData.x3d?.fieldOfView;
	if (camera.isOrthographicCamera) {
		const [minX, minY, maxX, maxY] = fieldOfView ?? [
			camera.left,
			camera.bottom,
			camera.right,
			camera.top,
		];
		const centerX = (minX + maxX) / 2;
		const centerY = (minY + maxY) / 2;
		// Landscape: the height spans minY..maxY; portrait: the width spans minX..maxX.
		const halfHeight = aspect >= 1 ? (maxY - minY) / 2 : (maxX - minX) / 2 / aspect;
		const halfWidth = halfHeight * aspect;
		camera.left = centerX - halfWidth;
		camera.right = centerX + halfWidth;
		camera.bottom = centerY - halfHeight;
		camera.top = centerY + halfHeight;
	} else {
		const fov = fieldOfView ?? MathUtils.degToRad(camera.fov);
		camera.aspect = aspect;
		const vertical = aspect >= 1 ? fov : 2 * Math.atan(Math.tan(fov / 2) / aspect);
		camera.fov = MathUtils.radToDeg(vertical);
	}
	camera.updateProjectionMatrix();
	return camera;
}

export default { type: ViewpointType, build, afterBuild: finishCameras };
