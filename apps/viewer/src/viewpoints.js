// X3D Viewpoints as the view camera sees them: fieldOfView spans the smaller
// side of the viewport (19775-1, 23.4.7), three.js's fov the vertical one.

const DEFAULT_FIELD_OF_VIEW = Math.PI / 4;

/** The vertical fov in degrees that shows `viewpoint`'s fieldOfView at this aspect. */
export function viewpointFov(viewpoint, aspect) {
	const fieldOfView = viewpoint.userData.x3d?.fieldOfView ?? DEFAULT_FIELD_OF_VIEW;
	const vertical = aspect >= 1 ? fieldOfView : 2 * Math.atan(Math.tan(fieldOfView / 2) / aspect);
	return (vertical * 180) / Math.PI;
}

/** A name for the viewpoint menu. */
export function viewpointLabel(viewpoint, index) {
	return viewpoint.userData.x3d?.description || viewpoint.name || `Viewpoint ${index + 1}`;
}
