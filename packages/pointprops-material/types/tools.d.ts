// Point-cloud tools: attribute colours, clipping, GPU picking, eye-dome lighting.
import {
	Box3,
	Camera,
	ColorRepresentation,
	DataTexture,
	Matrix4,
	Object3D,
	Plane,
	Vector2,
	Vector2Tuple,
	Vector3,
	Vector3Tuple,
	WebGLRenderer,
	WebGLRenderTarget,
} from 'three';
import { Pass } from 'three/examples/jsm/postprocessing/Pass.js';

export type ColorBy = 'color' | 'classification' | 'intensity' | 'elevation' | 'attribute';
export type GradientName = 'viridis' | 'inferno' | 'turbo' | 'grayscale';
/** [t, colour] stops, t ascending (usually in [0, 1]); colours sRGB (hex or CSS string). */
export type GradientStops = Array<[number, ColorRepresentation]>;

export declare const COLOR_BY: readonly ColorBy[];
export declare const GRADIENT_NAMES: readonly GradientName[];
/** [class, ASPRS LAS 1.4 name, sRGB hex] for classes 0–18 (QGIS's default colours). */
export declare const ASPRS_CLASSES: ReadonlyArray<readonly [number, string, number]>;
/** Gradient stops as [t, sRGB hex]. */
export declare const GRADIENTS: Readonly<
	Record<GradientName, ReadonlyArray<readonly [number, number]>>
>;
export declare function className(classValue: number): string;
/** The default colour of a class as 8-bit sRGB [r, g, b]. */
export declare function defaultClassColor(classValue: number): [number, number, number];
export declare function resolveGradient(gradient: GradientName | GradientStops): {
	name: GradientName | null;
	stops: Array<[number, [number, number, number]]>;
	even: boolean;
};

/** Colours (8-bit sRGB) and visibility of the 256 classes, one texture; shareable by many materials. */
export declare class ClassificationPalette {
	constructor();
	readonly isClassificationPalette: true;
	readonly texture: DataTexture;
	readonly version: number;
	/** How many classes are hidden (0: the visibility test is compiled out). */
	readonly hiddenCount: number;
	reset(): this;
	setColor(classValue: number, color: ColorRepresentation): this;
	getColor(classValue: number): [number, number, number];
	setVisible(classValue: number, visible: boolean): this;
	isVisible(classValue: number): boolean;
	dispose(): void;
}

export interface AttributeColorParameters {
	/** What colours the points; default 'color' (vertex or material colour, as before). */
	colorBy?: ColorBy;
	/** Default 'classification'. */
	classificationAttribute?: string;
	/** Default 'intensity'. */
	intensityAttribute?: string;
	/** The attribute colorBy 'attribute' reads; default null ('intensity'). */
	colorAttribute?: string | null;
	/** Default [0, 65535]. */
	intensityRange?: Vector2 | Vector2Tuple;
	/** Default 1. */
	intensityGamma?: number;
	/** World units; default [0, 1]. */
	elevationRange?: Vector2 | Vector2Tuple;
	/** World direction of elevation; default +Y (X3D's up). */
	elevationAxis?: Vector3 | Vector3Tuple;
	/** Default [0, 1]. */
	attributeRange?: Vector2 | Vector2Tuple;
	/** Elevation and attribute gradient; default 'viridis'. */
	gradient?: GradientName | GradientStops;
	/** 1: the attribute colour; 0: the point's own colour; between: a linear blend. Default 1. */
	attributeColorWeight?: number;
	classificationPalette?: ClassificationPalette;
}

export interface AttributeColorProperties {
	colorBy: ColorBy;
	classificationAttribute: string;
	intensityAttribute: string;
	colorAttribute: string | null;
	get intensityRange(): Vector2;
	set intensityRange(value: Vector2 | Vector2Tuple);
	intensityGamma: number;
	get elevationRange(): Vector2;
	set elevationRange(value: Vector2 | Vector2Tuple);
	get elevationAxis(): Vector3;
	set elevationAxis(value: Vector3 | Vector3Tuple);
	get attributeRange(): Vector2;
	set attributeRange(value: Vector2 | Vector2Tuple);
	get gradient(): GradientName | GradientStops;
	set gradient(value: GradientName | GradientStops);
	attributeColorWeight: number;
	classificationPalette: ClassificationPalette;
}

export type ClipMode = 'inside' | 'outside';
export declare const CLIP_MODES: readonly ClipMode[];
/** The six inward planes of a box placed by a matrix (float64). */
export declare function boxPlanes(box: Box3, matrix?: Matrix4): Plane[];

/** Boxes and planes clipping every material of a scene (meshes per fragment, points per point). */
export declare class PointCloudClipping {
	constructor(options?: { mode?: ClipMode });
	/** The planes the clipped materials share. */
	readonly planes: Plane[];
	/** The region, normals inward. */
	readonly regionPlanes: Plane[];
	mode: ClipMode;
	addBox(box: Box3, matrix?: Matrix4): this;
	addPlane(plane: Plane): this;
	clear(): this;
	/** Whether a world point survives, as the shaders decide. */
	keeps(point: Vector3): boolean;
	/** Clips every material under root; with a renderer, switches on its localClippingEnabled. */
	apply(root: Object3D, renderer?: WebGLRenderer): this;
	remove(): void;
}

export interface PickResult {
	kind: 'point' | 'mesh';
	object: Object3D;
	/** The point's vertex index; -1 for a mesh. */
	index: number;
	/** World coordinates in float64. */
	position: Vector3;
	/** The point's other attributes (normalized ones as getX returns them). */
	attributes: Record<string, number | number[]>;
	/** Eye-space depth of the hit. */
	depth: number;
	/** CSS pixel of the hit. */
	pixel: [number, number];
	/** Where the point's values were read: the CPU arrays, or the GPU when they were released. */
	source: 'cpu' | 'gpu';
}

/** GPU id-buffer picking of PointPropertiesMaterial points and meshes. */
export declare class PointPicker {
	constructor(renderer: WebGLRenderer, options?: { radius?: number });
	/** CSS pixels searched around the cursor. */
	radius: number;
	pick(scene: Object3D, camera: Camera, x: number, y: number): PickResult | null;
	dispose(): void;
}

export interface EyeDomeLightingOptions {
	/** Default 1. */
	strength?: number;
	/** Neighbour distance in device pixels; default 1.4. */
	radius?: number;
	/** MSAA samples of the scene target; default 0. */
	samples?: number;
}

export declare class EyeDomeLighting {
	constructor(renderer: WebGLRenderer, options?: EyeDomeLightingOptions);
	enabled: boolean;
	strength: number;
	radius: number;
	readonly target: WebGLRenderTarget;
	/** Draws the scene with EDL into output (null: the canvas). */
	render(scene: Object3D, camera: Camera, output?: WebGLRenderTarget | null): void;
	dispose(): void;
}

export declare class EDLPass extends Pass {
	constructor(scene: Object3D, camera: Camera, options?: EyeDomeLightingOptions);
	scene: Object3D;
	camera: Camera;
	edl: EyeDomeLighting | null;
}
