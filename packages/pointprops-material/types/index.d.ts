import {
	Camera,
	Color,
	ColorRepresentation,
	EventListener,
	MaterialEventMap,
	Matrix4,
	ShaderMaterial,
	ShaderMaterialParameters,
	Texture,
	Vector3,
	Vector3Tuple,
	WebGLRenderer,
} from 'three';

export declare const REVISION: string;

export type PointColorMode = 'POINT_COLOR' | 'TEXTURE_COLOR' | 'TEXTURE_AND_POINT_COLOR';
export type PointLighting = 'unlit' | 'sphere' | 'normals';
export type PointShape = 'square' | 'round';
export type PointDepth = 'flat' | 'sphere';
export type VertexColorSpace = 'linear' | 'srgb';
/** Where colours are mixed and lit: three.js's linear RGB, or sRGB as X3D browsers do (colour properties then hold sRGB values). */
export type WorkingColorSpace = 'linear' | 'srgb';

export declare const COLOR_MODES: readonly PointColorMode[];
export declare const LIGHTING_MODES: readonly PointLighting[];
export declare const SHAPES: readonly PointShape[];
export declare const DEPTH_MODES: readonly PointDepth[];
export declare const VERTEX_COLOR_SPACES: readonly VertexColorSpace[];
export declare const COLOR_SPACES: readonly WorkingColorSpace[];

/** X3D 4.0 PointProperties defaults (attenuation 1 0 0, sizes 1, the draft's colorMode). */
export declare const X3D_POINT_PROPERTIES: Readonly<{
	pointSizeScaleFactor: number;
	pointSizeMinValue: number;
	pointSizeMaxValue: number;
	attenuation: readonly [number, number, number];
	colorMode: PointColorMode;
}>;
/** X3D 4.0 Material defaults; colours are sRGB. */
export declare const X3D_MATERIAL: Readonly<{
	diffuseColor: readonly [number, number, number];
	emissiveColor: readonly [number, number, number];
	specularColor: readonly [number, number, number];
	shininess: number;
	ambientIntensity: number;
	transparency: number;
}>;
/** X3D 4.0 UnlitMaterial defaults. */
export declare const X3D_UNLIT_MATERIAL: Readonly<{
	emissiveColor: readonly [number, number, number];
	transparency: number;
}>;

export interface PointPropertiesMaterialParameters extends Omit<
	ShaderMaterialParameters,
	'vertexShader' | 'fragmentShader' | 'uniforms' | 'defines'
> {
	/** X3D pointSizeScaleFactor, default 1. */
	pointSizeScaleFactor?: number;
	/** X3D pointSizeMinValue in CSS pixels, default 1. */
	pointSizeMinValue?: number;
	/** X3D pointSizeMaxValue in CSS pixels, default 1. */
	pointSizeMaxValue?: number;
	/** X3D attenuation (a, b, c) over the eye-space Euclidean distance, default 1 0 0. */
	attenuation?: Vector3 | Vector3Tuple;
	/** How a map combines with the point colour, default TEXTURE_AND_POINT_COLOR (multiply). */
	colorMode?: PointColorMode;
	/** TEXTURE_AND_POINT_COLOR adds RGB (the draft's rule) instead of multiplying. Default false. */
	additiveColorMode?: boolean;
	/** The sprite every point shows, or null. */
	map?: Texture | null;
	/** Diffuse colour (lit points without vertex colours). Default sRGB 0.8 0.8 0.8. */
	color?: ColorRepresentation;
	/** Emissive colour; unlit points show it. Default white when unlit, black when lit. */
	emissive?: ColorRepresentation;
	/** Specular colour, default black. */
	specular?: ColorRepresentation;
	/** X3D shininess in [0, 1] (exponent shininess × 128), default 0.2. */
	shininess?: number;
	/** X3D Material ambientIntensity, scaling the scene's AmbientLights; default 0.2. */
	ambientIntensity?: number;
	/** Use the geometry's `color` attribute (RGB or RGBA) as the point colour. */
	vertexColors?: boolean;
	/** The `color` attribute's encoding, default 'linear' (three.js's convention). */
	vertexColorSpace?: VertexColorSpace;
	/** The working space, default 'linear'. */
	colorSpace?: WorkingColorSpace;
	/** Default 'unlit'. */
	lighting?: PointLighting;
	/** Default 'square'. */
	shape?: PointShape;
	/** Default 'flat'. */
	depth?: PointDepth;
	/** Splat sizes that follow the drawn octree's density (see setDensityTree). Default false. */
	densitySize?: boolean;
	/** densitySize: splats of this many spacings. Default 2 (no holes for square splats). */
	densitySizeScale?: number;
	/** densitySize: the largest size it gives, CSS pixels. Default 64. */
	densitySizeMax?: number;
	/** densitySize: where the tree gives a growth g, splats of at most 1 + this · (g − 1) × PointProperties' size. Default 1. */
	densityGrowthScale?: number;
}

/** A node of the drawn octree for densitySize: its spacing in world units and its drawn children. */
export interface DensityTreeNode {
	spacing: number;
	/**
	 * At most this many times PointProperties' size here: how much sparser the drawn points
	 * are than the whole cloud's (so that a budget keeps the full draw's look). 0 or none: no limit.
	 */
	growth?: number;
	/** Index in the parent, (x << 2) | (y << 1) | z. */
	octant?: number;
	children?: DensityTreeNode[];
}

/** X3D PointProperties field values; names in any case, values as numbers, arrays or attribute strings. */
export interface X3DPointPropertiesFields {
	pointSizeScaleFactor?: number | string;
	pointSizeMinValue?: number | string;
	pointSizeMaxValue?: number | string;
	attenuation?: ArrayLike<number> | string;
	/**
	 * The draft's name, read as another name for `attenuation` (3 numbers) when that is
	 * absent. The X3D loader resolves the draft's MFFloat rule itself and passes `attenuation`.
	 */
	pointSizeAttenuation?: ArrayLike<number> | string;
	colorMode?: PointColorMode | string;
	[name: string]: unknown;
}

/** X3D Material or UnlitMaterial field values; colours are sRGB. */
export interface X3DMaterialFields {
	/** Default 'Material'. */
	type?: 'Material' | 'UnlitMaterial' | string;
	diffuseColor?: ArrayLike<number> | string;
	emissiveColor?: ArrayLike<number> | string;
	specularColor?: ArrayLike<number> | string;
	shininess?: number | string;
	ambientIntensity?: number | string;
	transparency?: number | string;
	[name: string]: unknown;
}

export interface FromX3DOptions {
	/** The geometry has a `color` attribute (X3D Color or ColorRGBA). */
	vertexColors?: boolean;
	/** The colours have alpha (ColorRGBA, BinaryGeometry rgbaColors): blend. */
	vertexAlpha?: boolean;
	/** The geometry has a `normal` per point. */
	normals?: boolean;
	/** Default 'normals' with normals and a Material, else 'unlit'. */
	lighting?: PointLighting;
	/** Overrides the PointProperties colorMode. */
	colorMode?: PointColorMode;
	/** TEXTURE_AND_POINT_COLOR adds instead of multiplying. */
	additiveColorMode?: boolean;
	/** The `color` attribute's encoding, default 'linear'. */
	vertexColorSpace?: VertexColorSpace;
	/** The working space, default 'linear'. */
	colorSpace?: WorkingColorSpace;
	/** Default 'square'. */
	shape?: PointShape;
	/** Default 'flat'. */
	depth?: PointDepth;
	/** Density-following sizes (streaming octrees). */
	densitySize?: boolean;
	/**
	 * Receives every problem with the values (a loader feeds its own warnings with it);
	 * `node` says whose field it is. Default: console.warn.
	 */
	warn?: (message: string, field: string, node: 'pointProperties' | 'material') => void;
}

/**
 * How X3D points are lit, the one rule (fromX3D applies it, and a loader where it
 * chooses the material): unlit without a Material or with an UnlitMaterial; else the
 * asked lighting ('normals' only with normals: else unlit, with a problem to report),
 * by default 'normals' where there are normals, 'unlit' otherwise.
 */
export declare function x3dPointLighting(facts: {
	lighting?: PointLighting;
	normals: boolean;
	/** The X3D material node's type, null without one. */
	materialType: string | null;
}): { lighting: PointLighting; problem?: string };

export interface ClampedToDeviceRangeEvent {
	type: 'clampedToDeviceRange';
	/** The largest size the material can give a point, in device pixels. */
	size: number;
	/** The GPU's ALIASED_POINT_SIZE_RANGE. */
	range: [number, number];
	target: PointPropertiesMaterial;
}

export declare class PointPropertiesMaterial extends ShaderMaterial {
	constructor(parameters?: PointPropertiesMaterialParameters);
	readonly isPointPropertiesMaterial: true;

	/** The material a loader uses for a PointSet or POINTS BinaryGeometry; see README.md. */
	static fromX3D(
		pointProperties: X3DPointPropertiesFields | null,
		material: X3DMaterialFields | null,
		texture: Texture | null,
		options?: FromX3DOptions,
	): PointPropertiesMaterial;

	pointSizeScaleFactor: number;
	pointSizeMinValue: number;
	pointSizeMaxValue: number;
	get attenuation(): Vector3;
	set attenuation(value: Vector3 | Vector3Tuple);
	colorMode: PointColorMode;
	additiveColorMode: boolean;
	map: Texture | null;
	get color(): Color;
	set color(value: ColorRepresentation);
	get emissive(): Color;
	set emissive(value: ColorRepresentation);
	get specular(): Color;
	set specular(value: ColorRepresentation);
	shininess: number;
	ambientIntensity: number;
	vertexColorSpace: VertexColorSpace;
	colorSpace: WorkingColorSpace;
	lighting: PointLighting;
	shape: PointShape;
	depth: PointDepth;
	/** Each splat at least densitySizeScale × the spacing of the finest level drawn where it lies. */
	densitySize: boolean;
	densitySizeScale: number;
	densitySizeMax: number;
	densityGrowthScale: number;
	/** densitySize: world coordinates to the octree's root cube [0, 1]³. */
	readonly densityCubeFromWorld: Matrix4;
	/** The drawn octree for densitySize; `{ spacing }` alone gives every point that spacing. */
	setDensityTree(root: DensityTreeNode, cubeFromWorld?: Matrix4): this;

	/** True while the largest possible size exceeds the GPU's ALIASED_POINT_SIZE_RANGE (updated per render). */
	readonly clampedToDeviceRange: boolean;

	/** The largest size a point can get, in CSS pixels (the size at distance 0). */
	largestPointSize(): number;

	/** Feeds per-renderer uniforms (and densitySize's view transform); call it from an override. */
	onBeforeRender(renderer: WebGLRenderer, scene?: unknown, camera?: Camera): void;

	addEventListener(
		type: 'clampedToDeviceRange',
		listener: (event: ClampedToDeviceRangeEvent) => void,
	): void;
	addEventListener<T extends Extract<keyof MaterialEventMap, string>>(
		type: T,
		listener: EventListener<MaterialEventMap[T], T, this>,
	): void;
	removeEventListener(
		type: 'clampedToDeviceRange',
		listener: (event: ClampedToDeviceRangeEvent) => void,
	): void;
	removeEventListener<T extends Extract<keyof MaterialEventMap, string>>(
		type: T,
		listener: EventListener<MaterialEventMap[T], T, this>,
	): void;
}

// Point-cloud tools (types/tools.d.ts): attribute-colour options and properties of the material.
import type { AttributeColorParameters, AttributeColorProperties } from './tools';
export * from './tools';
// eslint-disable-next-line @typescript-eslint/no-empty-object-type
export interface PointPropertiesMaterialParameters extends AttributeColorParameters {}
// eslint-disable-next-line @typescript-eslint/no-empty-object-type
export interface PointPropertiesMaterial extends AttributeColorProperties {}
