// The float64 model of PointPropertiesMaterial's shaders (no three.js).
export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
/** RGB, or RGBA when a fourth component is given. */
export type Color3Or4 = [number, number, number] | [number, number, number, number];

export type PointColorMode = 'POINT_COLOR' | 'TEXTURE_COLOR' | 'TEXTURE_AND_POINT_COLOR';

export declare const COLOR_MODES: readonly PointColorMode[];
export declare const MIN_DENOMINATOR: number;
export declare const MAX_DISTANCE: number;

export interface SizeParams {
	pointSizeScaleFactor: number;
	pointSizeMinValue: number;
	pointSizeMaxValue: number;
	attenuation: readonly number[];
}

/** Material state with linear colours. */
export interface FragmentParams {
	color: Vec3;
	emissive: Vec3;
	specular: Vec3;
	shininess: number;
	ambientIntensity: number;
	opacity: number;
	lighting: 'unlit' | 'sphere' | 'normals';
	shape: 'square' | 'round';
	colorMode?: PointColorMode;
	additiveColorMode?: boolean;
	alphaTest?: number;
}

/** An RGBA8 texture in upload order (row 0 = v 0). */
export interface SpriteTexture {
	width: number;
	height: number;
	data: ArrayLike<number>;
	srgb?: boolean;
}

export interface DirectionalLightInput {
	type?: 'directional';
	/** Towards the light, eye space, unit length. */
	direction: Vec3;
	/** Colour × intensity, linear. */
	color: Vec3;
}

/** As three.js's pointLights uniforms hold it (eye space). */
export interface PointLightInput {
	type: 'point';
	position: Vec3;
	color: Vec3;
	distance: number;
	decay: number;
}

/** As three.js's spotLights uniforms hold it (eye space; direction towards the light). */
export interface SpotLightInput {
	type: 'spot';
	position: Vec3;
	direction: Vec3;
	color: Vec3;
	distance: number;
	decay: number;
	coneCos: number;
	penumbraCos: number;
}

export type LightInput = DirectionalLightInput | PointLightInput | SpotLightInput;

export interface FragmentContext {
	vertexColor?: Color3Or4;
	texture?: SpriteTexture;
	normal?: Vec3;
	viewDirection?: Vec3;
	viewPosition?: Vec3;
	/** Light colours in three.js's units (colour × intensity; intensity π is X3D's 1). */
	lights?: LightInput[];
	ambientLight?: Vec3;
	/** The splat's size in device pixels: round splats under √2 px keep their centre fragment. */
	pointSize?: number;
}

export type FragmentResult = { discarded: true } | { discarded: false; rgba: number[] };

export declare function viewDistance(eyePosition: ArrayLike<number>): number;
export declare function attenuatedSize(params: SizeParams, distance: number): number;
export declare function pointSize(
	params: SizeParams,
	eyePosition: ArrayLike<number>,
	pixelRatio?: number,
	deviceRange?: [number, number],
): number;
export declare function isPointDrawn(clipPosition: number[]): boolean;
export declare function srgbToLinear(c: number): number;
export declare function linearToSrgb(c: number): number;
export declare function encodeSRGB8(rgb: number[]): number[];
export declare function blendOverSRGB8(rgba: number[], background8: number[]): number[];
export declare function splatPixels(
	center: Vec2,
	size: number,
): Array<{ x: number; y: number; pointCoord: Vec2 }>;
export declare function discCoord(pointCoord: Vec2): Vec2;
/** The squared disc radius beyond which a round splat of `size` device pixels discards. */
export declare function roundLimit2(size: number): number;
export declare function sphereNormal(pointCoord: Vec2): Vec3;
export declare function sampleSprite(texture: SpriteTexture, pointCoord: Vec2): number[];
export declare function fragmentColor(
	params: FragmentParams,
	pointCoord: Vec2,
	context?: FragmentContext,
): FragmentResult;
export declare function blinnPhong(
	params: FragmentParams,
	surface: number[],
	normal: Vec3,
	viewDirection: Vec3,
	context: FragmentContext,
): number[];
export declare function incidentLight(
	light: LightInput,
	viewPosition: Vec3,
): { direction: Vec3; color: Vec3 };
export declare function distanceFalloff(
	distance: number,
	cutoffDistance: number,
	decay: number,
): number;
export declare function coneFalloff(coneCos: number, penumbraCos: number, angleCos: number): number;
export declare function specularFactor(
	shininess: number,
	normal: Vec3,
	lightDirection: Vec3,
	viewDirection: Vec3,
): number;
export declare function sphereFragmentDepth(
	projection: ArrayLike<number>,
	eyeCenter: Vec3,
	radius: number,
	pointCoord: Vec2,
): number;
export declare function splatEyeRadius(
	deviceSize: number,
	clipW: number,
	projection: ArrayLike<number>,
	viewportHeight: number,
): number;

/** A gradient's sRGB colour at t: piecewise linear between ascending stops [[t, [r, g, b]], …]. */
export declare function gradientColor(stops: Array<[number, Vec3]>, t: number): Vec3;
/** clamp((value − min) / (max − min), 0, 1)^gamma. */
export declare function scalarPosition(
	value: number,
	range: [number, number],
	gamma?: number,
): number;
/** The world position along the world elevation axis (default +Y). */
export declare function elevation(
	worldPosition: ArrayLike<number>,
	axis?: ArrayLike<number>,
): number;
/** An sRGB attribute colour decoded and blended with the linear point colour. */
export declare function attributeColor(
	srgb: number[],
	pointColor?: number[],
	weight?: number,
): Vec3;
/** Whether a world point survives clipping planes (positive side kept in 'inside' mode). */
export declare function keptByClipping(
	worldPosition: ArrayLike<number>,
	planes: Array<{ normal: ArrayLike<number>; constant: number }>,
	mode?: 'inside' | 'outside',
): boolean;

/** A node of the drawn octree (as PointPropertiesMaterial.setDensityTree takes it). */
export interface DensityTreeNode {
	spacing: number;
	/** At most this many times PointProperties' size here (0 or none: no limit). */
	growth?: number;
	octant?: number;
	children?: DensityTreeNode[];
}

/** densitySize: the spacing of the finest drawn level where a point lies (cubePosition in the root cube, [0, 1]³). */
export function drawnSpacing(tree: DensityTreeNode, cubePosition: [number, number, number]): number;

/** densitySize: the drawn octree's node whose region holds cubePosition. */
export function drawnNode(
	tree: DensityTreeNode,
	cubePosition: [number, number, number],
): DensityTreeNode;

/** densitySize's splat in device pixels. */
export function densityPointSize(
	parameters: {
		spacing: number;
		scale?: number;
		projection: ArrayLike<number>;
		viewportHeight: number;
		clipW: number;
		attenuatedSize?: number;
		max?: number;
		pixelRatio?: number;
		growth?: number;
		growthScale?: number;
	},
	deviceRange?: [number, number],
): number;
