// X3D's fieldOfView spans the smaller side of the viewport, three.js's fov the
// height: applyViewpointAspect fits a camera built from a Viewpoint or
// OrthoViewpoint to a viewport.
import { MathUtils } from 'three';

/** The aspects applyViewpointAspect accepts; others are clamped to them. */
export const MIN_ASPECT = 1e-6;
export const MAX_ASPECT = 1e6;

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
	// A viewport of no size (a hidden canvas: 0 / 0) is taken as square, and aspects
	// are kept within 10⁻⁶..10⁶, where the projection of a checked camera stays finite.
	if (!(aspect > 0)) aspect = 1;
	aspect = Math.min(Math.max(aspect, MIN_ASPECT), MAX_ASPECT);
	const fieldOfView = camera.userData.x3d?.fieldOfView;
	if ('isOrthographicCamera' in camera) {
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
