// What Viewpoint and OrthoViewpoint share: the pose, the user data, the result
// list, the animation targets, and the pass after the build that orders the
// cameras and chooses the automatic clipping distances.
import { Box3, QuaternionKeyframeTrack, Sphere, Vector3, VectorKeyframeTrack } from 'three';
import { quaternionFromRotation } from '../Grouping/Transform.js';
import { isMainScene, rootOf, sortBindables } from '../../scene-graph.js';
import { MAX_ASPECT, MIN_ASPECT, applyViewpointAspect } from './aspect.js';

const DEFAULT_AVATAR_SIZE = 0.25; // NavigationInfo avatarSize[0]

/** Position and orientation in the parent's coordinates; the camera looks along −Z with +Y up, as X3D's. */
/**
 * The animation targets of Viewpoint and OrthoViewpoint.
 * @type {Record<string, import('../../../../types/index.js').AnimationTarget>}
 */
export const viewpointTargets = {
	position: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'position', VectorKeyframeTrack),
	orientation: (node, context, { objectChannel, rotationsToQuaternions }) =>
		objectChannel(node, context, 'quaternion', QuaternionKeyframeTrack, {
			convert: rotationsToQuaternions,
		}),
};

export function placeCamera(camera, node) {
	camera.position.fromArray(node.fields.position);
	quaternionFromRotation(node.fields.orientation, camera.quaternion);
}

/** The Viewpoint fields that three.js's camera has no place for. */
export function viewpointUserData(node) {
	const f = node.fields;
	return {
		description: f.description,
		centerOfRotation: Array.from(f.centerOfRotation),
		jump: f.jump,
		retainUserOffsets: f.retainUserOffsets,
		viewAll: f.viewAll,
		nearDistance: f.nearDistance,
		farDistance: f.farDistance,
	};
}

/** Adds a built camera to the results (sorted into document order after the build). */
export function registerCamera(camera, node, context) {
	context.shared.cameras.push(camera);
	cameraNodes(context.shared).set(camera, node);
}

function cameraNodes(shared) {
	return shared.x3dCameraNodes ?? (shared.x3dCameraNodes = new Map());
}

/**
 * After the main scene is built: cameras in document order (the first is the one
 * X3D binds), then clipping distances for those that ask for automatic ones.
 */
export function finishCameras(context) {
	if (!isMainScene(context) || context.cache.has('x3d:camerasFinished')) return;
	context.cache.set('x3d:camerasFinished', true);
	const nodes = cameraNodes(context.shared);
	sortBindables(context, context.shared.cameras, (camera) => nodes.get(camera));
	for (const camera of context.shared.cameras) {
		const node = nodes.get(camera);
		if (!node || camera.userData.x3d.clipping) continue;
		setClipping(camera, node, context);
	}
}

/**
 * nearDistance / farDistance −1 (X3D: chosen by the browser). far: NavigationInfo's
 * visibilityLimit when set, else twice the distance from the camera to the far
 * side of the scene's bounding sphere (room for a camera that flies through it);
 * three.js's 2000 for an empty scene. near: avatarSize[0] / 2 (X3D's collision
 * radius, 0.125 by default), kept within far·[10⁻⁶, 10⁻²] so the depth buffer
 * keeps its precision on large scenes and small scenes are not clipped away.
 */
function setClipping(camera, node, context) {
	const navigation = navigationInfoOf(node, context);
	let near = node.fields.nearDistance;
	let far = node.fields.farDistance;
	const autoNear = !(near > 0);
	const autoFar = !(far > 0);
	if (autoFar) {
		if (navigation.visibilityLimit > 0) far = navigation.visibilityLimit;
		else far = sceneReach(camera, context) ?? 2000;
		if (!autoNear) far = Math.max(far, near * 2);
	}
	if (autoNear) {
		const avatar = navigation.avatarSize?.[0] > 0 ? navigation.avatarSize[0] : DEFAULT_AVATAR_SIZE;
		near = Math.min(Math.max(avatar / 2, far * 1e-6), far * 1e-2);
	}
	if (!(far > near)) {
		const message = `farDistance ${far} is not beyond nearDistance ${near}; ${near * 1e4} used`;
		context.warn(node, message, { field: 'farDistance' });
		far = near * 1e4;
	}
	camera.near = near;
	camera.far = far;
	camera.userData.x3d.clipping = { near, far, automatic: autoNear || autoFar };
	camera.updateProjectionMatrix();
	if (!projectsFinitely(camera)) {
		// Finite values can still make no projection (a subnormal near distance or field
		// of view, extents lost against their centre in float64): three.js's defaults.
		context.warn(
			node,
			'fieldOfView, nearDistance and farDistance make no finite projection; fieldOfView π/4 (or -1 -1 1 1), near 0.1 and far 2000 used',
			{ field: 'fieldOfView' },
		);
		camera.userData.x3d.fieldOfView = camera.isOrthographicCamera ? [-1, -1, 1, 1] : Math.PI / 4;
		camera.near = 0.1;
		camera.far = 2000;
		camera.userData.x3d.clipping = { near: 0.1, far: 2000, automatic: false };
		applyViewpointAspect(camera, 1);
	}
}

/** Whether the projection (and its inverse) stay finite at every aspect applyViewpointAspect accepts. */
function projectsFinitely(camera) {
	let finite = true;
	for (const aspect of [MIN_ASPECT, 1, MAX_ASPECT]) {
		applyViewpointAspect(camera, aspect);
		for (const matrix of [camera.projectionMatrix, camera.projectionMatrixInverse])
			if (!matrix.elements.every(Number.isFinite)) finite = false;
	}
	applyViewpointAspect(camera, 1);
	return finite;
}

/** The Viewpoint's own NavigationInfo (X3D 4), else the first of the scene, else X3D's defaults. */
function navigationInfoOf(node, context) {
	const own = node.fields.navigationInfo;
	if (own?.fields)
		return { avatarSize: own.fields.avatarSize, visibilityLimit: own.fields.visibilityLimit };
	return (
		context.shared.navigationInfos[0] ?? { avatarSize: [DEFAULT_AVATAR_SIZE], visibilityLimit: 0 }
	);
}

const _position = new Vector3();

function sceneReach(camera, context) {
	const root = rootOf(camera);
	const bounds = context.memo(root, () => {
		root.updateMatrixWorld(true);
		const box = new Box3().setFromObject(root);
		return box.isEmpty() ? null : box.getBoundingSphere(new Sphere());
	});
	if (!bounds || !Number.isFinite(bounds.radius)) return null;
	camera.getWorldPosition(_position);
	return Math.max(2 * (_position.distanceTo(bounds.center) + bounds.radius), 1e-3);
}
