// Fields of X3D's abstract node types (19775-1), shared by the concrete node
// modules the way the standard's interface hierarchy shares them.

/** X3DBoundedObject (and X3DOM's bounding-box display). */
export const boundedObjectFields = {
	bboxCenter: ['SFVec3f', [0, 0, 0]],
	bboxSize: ['SFVec3f', [-1, -1, -1]],
	visible: ['SFBool', true],
	bboxDisplay: ['SFBool', false],
	bboxMargin: ['SFFloat', 0.01],
	bboxColor: ['SFColor', [1, 1, 0]],
};

/** X3DGroupingNode. */
export const groupingFields = { children: ['MFNode'], ...boundedObjectFields };

/** The property nodes of X3DGeometryNodes made of coordinates (points, lines, X3DComposedGeometryNode). */
export const coordinateGeometryFields = {
	attrib: ['MFNode'],
	color: ['SFNode'],
	coord: ['SFNode'],
	fogCoord: ['SFNode'],
	normal: ['SFNode'],
};

/** X3DComposedGeometryNode. */
export const composedGeometryFields = {
	...coordinateGeometryFields,
	texCoord: ['SFNode'],
	ccw: ['SFBool', true],
	colorPerVertex: ['SFBool', true],
	normalPerVertex: ['SFBool', true],
	solid: ['SFBool', true],
};

/** X3DLightNode (with X3DOM's shadowIntensity). */
export const lightFields = {
	ambientIntensity: ['SFFloat', 0],
	color: ['SFColor', [1, 1, 1]],
	intensity: ['SFFloat', 1],
	on: ['SFBool', true],
	shadows: ['SFBool', false],
	shadowIntensity: ['SFFloat', 1],
};

/**
 * X3DInterpolatorNode, whose keyValue type is the concrete node's, with X3DOM's
 * `interpolation` (LINEAR, STEP, CUBICSPLINE; written by glTF converters).
 */
export const interpolatorFields = (keyValueType) => ({
	key: ['MFFloat'],
	keyValue: [keyValueType],
	interpolation: ['SFString', 'LINEAR'],
});

/** X3DViewpointNode (fieldOfView is the concrete node's), with X3DOM's zNear/zFar as aliases. */
export const viewpointFields = {
	centerOfRotation: ['SFVec3f', [0, 0, 0]],
	description: ['SFString', ''],
	jump: ['SFBool', true],
	orientation: ['SFRotation', [0, 0, 1, 0]],
	position: ['SFVec3f', [0, 0, 10]],
	retainUserOffsets: ['SFBool', false],
	nearDistance: ['SFFloat', -1],
	farDistance: ['SFFloat', -1],
	viewAll: ['SFBool', false],
	navigationInfo: ['SFNode'],
};
export const viewpointAliases = { zNear: 'nearDistance', zFar: 'farDistance' };

/** The texture and mapping pairs X3D 4 materials have for emission, normals and occlusion. */
export const materialTextureFields = {
	emissiveTexture: ['SFNode'],
	emissiveTextureMapping: ['SFString', ''],
	normalScale: ['SFFloat', 1],
	normalTexture: ['SFNode'],
	normalTextureMapping: ['SFString', ''],
	occlusionStrength: ['SFFloat', 1],
	occlusionTexture: ['SFNode'],
	occlusionTextureMapping: ['SFString', ''],
};
