import {
	AnimationAction,
	AnimationClip,
	AnimationMixer,
	OrthographicCamera,
	PerspectiveCamera,
	BufferGeometry,
	Camera,
	Color,
	DirectionalLight,
	Fog,
	FogExp2,
	Group,
	KeyframeTrack,
	Light,
	LOD,
	Loader,
	LoadingManager,
	Material,
	Matrix4,
	Object3D,
	Object3DEventMap,
	Scene,
	Texture,
	Vector2,
	Vector3,
} from 'three';
import type { Diagnostic, Diagnostics, NodeType, X3DDocument, X3DNode, X3DScene } from './core.js';

export * from './core.js';

/** What a geometry handler gives the Shape: one drawable part of a geometry node. */
export interface GeometryPart {
	geometry: BufferGeometry;
	/** Lines are drawn as LineSegments. */
	primitive: 'points' | 'lines' | 'triangles';
	vertexColors?: boolean;
	vertexAlpha?: boolean;
	/** Encoding of the colour attribute: 'srgb' when file bytes are uploaded as they are. */
	colorSpace?: 'linear' | 'srgb';
	/** The geometry has a normal attribute meant for lighting. */
	normals?: boolean;
	/** Back faces may be culled (default true). */
	solid?: boolean;
	/** False when the node asks for no lighting (BinaryGeometry lit="false"). */
	lit?: boolean;
	/** Local matrix of the drawn object (BinaryGeometry's dequantisation, CoordinateDouble's offset). */
	matrix?: Matrix4;
	/** Splat sizes from the drawn levels' spacing (a streaming point octree's nodes). */
	densitySize?: boolean;
}

/** A value, or a promise of it (the context awaits every handler). */
export type MaybePromise<T> = T | Promise<T>;

/** What a material hook is told of the geometry part it draws (its geometry is not read). */
export type MaterialPart = Omit<GeometryPart, 'geometry' | 'matrix'>;

/** The rest of the Shape's appearance, for a material hook. */
export interface MaterialRequest {
	/** The Shape's Appearance. */
	appearance: X3DNode;
	/** The Appearance's texture, TextureTransform applied, or null. */
	texture: Texture | null;
}

/** Where the key values of an animated field go: one KeyframeTrack per object. */
export interface AnimationChannel {
	/** The Object3Ds that show the field; each track is named `${object.uuid}.${property}`. */
	objects: Object3D[];
	/** The PropertyBinding path below each object: 'position', 'material.color'… */
	property: string;
	Track: typeof KeyframeTrack;
	/** X3D's key values (all keys, one after another) as the track's values; default: as they are. */
	convert?(values: Float32Array): ArrayLike<number>;
	/** Run once on the converted values before the track plays (e.g. make the material transparent). */
	prepare?(values: ArrayLike<number>): void;
}

/** A target that makes its tracks itself (Coordinate and Normal: morph targets). */
export interface AnimationTracks {
	tracks(
		frames: { keys: Float64Array; values: Float32Array; width: number },
		duration: number,
		source: { interpolator: X3DNode; warn(message: string): void },
	): Promise<KeyframeTrack[]>;
}

/**
 * The animation component's helpers, handed to every AnimationTarget: handlers import
 * no animation code, so a loader without the animation component bundles none.
 */
export interface AnimationHelpers {
	/** A property of every Object3D built for the node, or of the object `objectFor` picks beside each. */
	objectChannel(
		node: X3DNode,
		context: BuildContext,
		property: string,
		Track: typeof KeyframeTrack,
		options?: {
			convert?: (values: Float32Array) => ArrayLike<number>;
			objectFor?: (object: Object3D, context: BuildContext, node: X3DNode) => Object3D;
		},
	): AnimationChannel;
	/**
	 * An X3D material field (diffuseColor, baseColor, emissiveColor, specularColor,
	 * transparency, shininess, metallic, roughness) on each three.js material made with
	 * the node, by the property that shows it there (color, emissive, opacity…).
	 */
	materialChannels(node: X3DNode, context: BuildContext, field: string): AnimationChannel[];
	/** A PointProperties field on the PointPropertiesMaterial uniform of its name. */
	pointMaterialChannels(node: X3DNode, context: BuildContext, field: string): AnimationChannel[];
	/** A list field (Coordinate.point, Normal.vector) as morph targets of the geometries using the node. */
	morphTargets(
		node: X3DNode,
		context: BuildContext,
		field: string,
		attribute: 'position' | 'normal',
	): AnimationTracks;
	/** X3D's sRGB colours (3 a key) as linear RGB. */
	toLinear(values: Float32Array): Float32Array;
	scaledBy(factor: number): (values: Float32Array) => Float32Array;
	/** X3D rotations (axis, angle) as quaternions, each on the side of the one before. */
	rotationsToQuaternions(values: Float32Array): Float32Array;
}

/**
 * Where an interpolator's values for `field` of `node` go (the field's declared name;
 * its type already matches the interpolator's), asked once the scene is built.
 */
export type AnimationTarget = (
	node: X3DNode,
	context: BuildContext,
	animation: AnimationHelpers,
	field: string,
) => AnimationChannel | AnimationChannel[] | AnimationTracks;

/**
 * How one X3D node type becomes three.js objects. The loader's own handlers are
 * checked against this declaration (tsconfig.src.json); a handler with none of the
 * methods declares a node type that others read (Coordinate, Material…).
 */
export interface NodeHandler {
	type: NodeType;
	/** Child nodes (groups, Shape, lights, viewpoints): an Object3D. */
	build?(node: X3DNode, context: BuildContext): MaybePromise<Object3D | null>;
	/** Geometry nodes: one or more parts. */
	geometry?(
		node: X3DNode,
		context: BuildContext,
	): MaybePromise<GeometryPart | GeometryPart[] | null>;
	/**
	 * Geometry nodes whose parts depend on their field values only (the primitives):
	 * nodes of the type with equal values and no DEF share one geometry, as USEs do.
	 */
	sharesGeometryByValue?: boolean;
	/** Texture nodes. */
	texture?(node: X3DNode, context: BuildContext): MaybePromise<Texture | null>;
	/** A scene-wide pass after the tree is built (ROUTEs → AnimationClips). */
	afterBuild?(context: BuildContext): Promise<void> | void;
	/**
	 * Material nodes (an Appearance's `material` or `backMaterial`): the three.js material
	 * of one kind of geometry part, made once per (Appearance, kind of part) and shared.
	 * null leaves the part to X3D's drawing: lines and points in the node's emissiveColor
	 * (PointProperties' material for points that need it), faces unlit white. The loader
	 * then sets the name, `userData.x3d`, and the colour-space patch by
	 * `userData.colorSpace` ('srgb' | 'linear'; absent: 'linear', three's own workflow).
	 * A material whose `userData` has a `backMaterial` (a material, or null: the front one
	 * draws both sides) has decided its back faces; otherwise Appearance.backMaterial does.
	 */
	material?(
		node: X3DNode,
		part: MaterialPart,
		context: BuildContext,
		request: MaterialRequest,
	): MaybePromise<Material | null>;
	/** The fields an interpolator may drive (by declared name), and where their values go. */
	targets?: Record<string, AnimationTarget>;
}

export interface SharedBuildState {
	cameras: Camera[];
	lights: Light[];
	animations: AnimationClip[];
	backgrounds: X3DBackground[];
	navigationInfos: X3DNavigationInfo[];
	worldInfo: { title: string; info: string[] } | null;
	[key: string]: unknown;
}

/** The state of one build; handlers ask it for child objects, geometry, textures and files. */
export class BuildContext {
	loader: X3DLoaderBase;
	manager: LoadingManager;
	options: X3DLoaderOptions;
	diagnostics: Diagnostics;
	scene: X3DScene;
	baseURL: string;
	shared: SharedBuildState;
	handlerOf(node: X3DNode): NodeHandler | undefined;
	warn(node: X3DNode | null, message: string, where?: Partial<Diagnostic>): Diagnostic;
	error(node: X3DNode | null, message: string, where?: Partial<Diagnostic>): Diagnostic;
	/** The Object3D of a child node: built once, cloned (sharing geometry and materials) for USEs. */
	object(node: X3DNode): Promise<Object3D | null>;
	addChildren<T extends Object3D>(parent: T, nodes: X3DNode[]): Promise<T>;
	geometry(node: X3DNode): Promise<GeometryPart[] | null>;
	texture(node: X3DNode): Promise<Texture | null>;
	memo<T>(key: unknown, make: () => T): T;
	resolveURL(url: string): string;
	/**
	 * Fetches the first of `urls` that loads (each resolved by resolveURL). null after a
	 * warning (none with `quiet`) when none loads; with `detailed`, `{ data: null, failure }`.
	 */
	loadFile(
		urls: string[],
		node: X3DNode,
		options?: {
			responseType?: 'arraybuffer' | 'text';
			field?: string;
			quiet?: boolean;
			detailed?: false;
		},
	): Promise<{ data: ArrayBuffer | string; url: string } | null>;
	loadFile(
		urls: string[],
		node: X3DNode,
		options: {
			responseType?: 'arraybuffer' | 'text';
			field?: string;
			quiet?: boolean;
			detailed: true;
		},
	): Promise<{ data: ArrayBuffer | string; url: string } | { data: null; failure: string }>;
	/** Fetches one URL already resolved by resolveURL, through the LoadingManager. */
	fetchURL(url: string, responseType?: 'arraybuffer' | 'text'): Promise<ArrayBuffer | string>;
	loadTexture(urls: string[], node: X3DNode): Promise<Texture | null>;
	/** A copy of a built object for a USE, or null (after a warning) past maxObjects. */
	copyWithinLimit<T extends Object3D>(node: X3DNode, built: T): T | null;
	/** The gzip limits of the options, for inflating. */
	inflateLimits(): { maxBytes: number; maxRatio: number };
	instancesOf(node: X3DNode): Object3D[];
	/**
	 * The drawn objects whose material was made with `node` in their Appearance's
	 * `field` (default: the field the node type goes in, e.g. 'material'), one
	 * [material, object] pair per distinct three.js material: where an appearance
	 * node's animation channels go.
	 */
	drawnWith(node: X3DNode, field?: string): [Material, Object3D][];
}

export interface X3DLoaderOptions {
	/** Warnings become errors. */
	strict: boolean;
	/** Read every <x3d> element of a page, not only the first. */
	allScenes: boolean;
	/**
	 * 'x3d' (default): colours mixed and lit as X3D browsers do (X_ITE's LINEAR_WHEN_PHYSICAL_MATERIAL):
	 * Material, UnlitMaterial, lines and points in sRGB, PhysicalMaterial in linear RGB.
	 * 'linear': three.js's linear workflow for every material. Material is lit by X3D's equation in both.
	 */
	colorModel?: 'x3d' | 'linear';
	/** Lighting of points: 'unlit' (X3D's rule for points without normals), 'sphere' (lit splats) or 'normals'. */
	pointLighting?: 'unlit' | 'sphere' | 'normals';
	/** Keep CPU copies of binary buffers after upload (for raycasting, computeBoundingBox, clone). */
	keepBinaryData: boolean;
	/**
	 * BinaryGeometry bounds: 'declared' (X3DOM's position ± size/2, one quantisation
	 * step wider; no pass over the data) or 'data' (exact, one pass over the points).
	 */
	binaryBounds?: 'declared' | 'data';
	/** x3d-pack point octrees (docs/point-octree.md): streamed under a point budget (default) or built as plain X3D. */
	pointOctrees?: 'stream' | 'static';
	/** Streaming clouds: points drawn per frame at most (default 1,000,000). */
	pointBudget?: number;
	/** Streaming clouds: GPU bytes of point buffers kept at most (default 256 MiB). */
	pointMemoryBudget?: number;
	/** Streaming clouds: splat sizes that follow the drawn level's density (default false). */
	densitySize?: boolean;
	/** Streaming clouds' tuning. */
	streaming?: Partial<
		Pick<
			StreamingPointCloud,
			'minNodePixels' | 'maxRequests' | 'maxBytesInFlight' | 'maxUploadsPerFrame' | 'attributes'
		>
	>;
	/**
	 * Text's fonts by X3D family name: SERIF, SANS, TYPEWRITER (replacing the bundled
	 * Droid Serif, Arimo, Cousine) or any name a FontStyle's family lists (matched in
	 * any case). A font for every style, or one per style.
	 */
	fonts?: Record<string, X3DFont | Partial<Record<X3DFontStyleName, X3DFont>>>;
	/**
	 * Extra per-point buffers that x3d-pack declares on BinaryGeometry (MetadataSet
	 * `x3d-pack:attributes`), as non-normalized BufferAttributes of their names:
	 * 'all' (default), 'none', or the names to load.
	 */
	binaryAttributes?: 'all' | 'none' | string[];
	/** Called for every warning as it happens. */
	onWarning?: (diagnostic: Diagnostic) => void;
	/**
	 * Where resources may be fetched from: origins ('https://example.org') or a function.
	 * Default: every http(s) origin in browsers, the root scene's origin elsewhere (Node).
	 * Only http:, https:, data: and blob: URLs are ever fetched.
	 */
	allowedOrigins?: string[] | ((url: URL) => boolean);
	/** Element nesting depth; deeper elements are left out (256). */
	maxDepth?: number;
	/** Elements read from one file; later ones are left out with what they hold (100,000). */
	maxElements?: number;
	/** Inline files loaded in all (256). */
	maxInlines?: number;
	/** Inlines inside Inlines (32). */
	maxInlineDepth?: number;
	/** three.js objects, USE copies counted (20,000). */
	maxObjects?: number;
	/** Vertices of one Sphere, Cone or Cylinder, or of an ElevationGrid short of heights (100,000). */
	maxPrimitiveVertices?: number;
	/** Vertices of one concave polygon; larger ones are left out (10,000). */
	maxConcavePolygonVertices?: number;
	/** Pixels of one texture (8192²). */
	maxTexturePixels?: number;
	/** Bytes of one fetched file (1 GiB). */
	maxFileBytes?: number;
	/** Bytes one gzip stream may inflate to (512 MiB). */
	maxInflatedBytes?: number;
	/** Times its own size one gzip stream may inflate to (100). */
	maxInflateRatio?: number;
	/** Milliseconds a fetch may take (30,000). */
	fetchTimeout?: number;
	[option: string]: unknown;
}

/** One node of a point octree, as the streaming cloud knows it. */
export interface OctreeNode {
	/** Potree's name: r, r4, r47… */
	name: string;
	depth: number;
	/** Index in its parent, (x << 2) | (y << 1) | z; −1 for the root. */
	octant: number;
	parent: OctreeNode | null;
	children: OctreeNode[];
	/** The tight box of the subtree, in the cloud's coordinates. */
	box: { min: number[]; max: number[] };
	/** The node's own points. */
	count: number;
	spacing: number;
	levelSpacing: number[];
	levelCounts: number[];
}

export interface StreamingPointCloudStats {
	budget: number;
	/** Points drawn by the last update. */
	shown: number;
	/** Points of the nodes fetched and kept. */
	loaded: number;
	/** Points of the whole cloud. */
	total: number;
	nodesShown: number;
	nodesLoaded: number;
	nodesFailed: number;
	/** Bytes of node buffers on the GPU. */
	gpuBytes: number;
	/** Bytes of the nodes kept (on the GPU, or fetched and waiting for their upload). */
	bytes: number;
	memoryBudget: number;
	/** Nodes being fetched. */
	requests: number;
	bytesInFlight: number;
	/** Nodes the view wants are being fetched or wait for their upload. */
	loading: boolean;
	/** The memory budget stopped a fetch the view wants. */
	memoryLimited: boolean;
}

export interface StreamingPointCloudEventMap extends Object3DEventMap {
	nodeload: { node: OctreeNode };
	nodeevict: { node: OctreeNode };
	nodeerror: { node: OctreeNode; error: unknown };
	dispose: object;
}

/**
 * An x3d-pack point octree streamed under a point budget, in place of the
 * Transform's or Group's children. Call `update(camera, renderer)` once per
 * frame before rendering. (Built by the loader, in a chunk loaded only by scenes
 * that have such a cloud: there is no class to import; test `isStreamingPointCloud`.)
 */
export interface StreamingPointCloud extends Group<StreamingPointCloudEventMap> {
	readonly isStreamingPointCloud: true;
	/** The x3d-pack MetadataSet's values: layout, points, spacing, depth, cube, attributes. */
	readonly info: {
		layout: 'octree' | 'single' | string;
		version: number;
		points: number;
		spacing: number;
		depth: number;
		cube: { min: number[]; size: number } | null;
		attributes: { name: string; type: string; components: number }[];
	};
	readonly root: OctreeNode;
	/** The one material of every node. */
	material: Material;
	pointBudget: number;
	memoryBudget: number;
	/** Nodes whose bounding sphere projects to a smaller radius (CSS px) are not drawn; the root always is. */
	minNodePixels: number;
	maxRequests: number;
	maxBytesInFlight: number;
	maxUploadsPerFrame: number;
	/** Density-following splat sizes (needs a PointPropertiesMaterial). */
	densitySize: boolean;
	/** Extra attribute buffers fetched, by name. */
	attributes: string[];
	/** What the last update drew. */
	readonly drawn: { node: OctreeNode; count: number }[];
	readonly stats: StreamingPointCloudStats;
	readonly loading: boolean;
	/** Chooses, shows and fetches nodes for this camera and viewport. */
	update(
		camera: Camera,
		renderer: { getSize(target: Vector2): Vector2 } | null,
	): StreamingPointCloudStats;
	/** Stops fetching and frees every node's GPU buffers and the material. */
	dispose(): void;
}

/** three.js typeface data: what three's FontLoader reads (`kerning` is optional: pairs of characters → font units). */
export interface TypefaceData {
	resolution: number;
	glyphs: Record<string, { ha: number; x_min?: number; x_max?: number; o?: string }>;
	ascender?: number;
	descender?: number;
	boundingBox?: { xMin: number; yMin: number; xMax: number; yMax: number };
	familyName?: string;
	kerning?: Record<string, number>;
	[key: string]: unknown;
}

/** A font for Text: a three.js `Font` (three/examples/jsm/loaders/FontLoader.js), typeface data, or the URL of a typeface JSON file. */
export type X3DFont = { isFont: true; data: object } | TypefaceData | string;

/** FontStyle's styles. */
export type X3DFontStyleName = 'PLAIN' | 'BOLD' | 'ITALIC' | 'BOLDITALIC';

/** `geometry.userData.text` of a Text geometry: X3D's output fields and the face drawn. */
export interface X3DTextInfo {
	/** The upper left corner of textBounds (local coordinates, z = 0). */
	origin: [number, number, number];
	/** Width and height of the ink of the text (of the line boxes for vertical text). */
	textBounds: [number, number];
	/** Per line: its length and thickness (horizontal), or thickness and length (vertical). */
	lineBounds: [number, number][];
	/** The X3D family drawn (SERIF, SANS, TYPEWRITER or an app font's name). */
	family: string;
	style: X3DFontStyleName;
	/** The font's own family name, e.g. 'Droid Serif'. */
	fontName: string;
	/** ITALIC drawn as a sheared upright face (no italic face in the family). */
	synthesizedItalic: boolean;
}

/**
 * The bound Background (the first); the loader sets `result.scene.background` from it
 * unless transparency is 1, and `scene.add(result.scene)` passes it on to a Scene that
 * has no background (see X3DResult.applyEnvironment).
 */
export interface X3DBackground {
	/** skyColor's first entry, linear. */
	color: Color;
	/** A sky/ground gradient (equirectangular) or the six images (CubeTexture), when the node has them. */
	texture: Texture | null;
	skyColor: number[];
	skyAngle: number[];
	groundColor: number[];
	groundAngle: number[];
	transparency: number;
	node: X3DNode;
}

export interface X3DNavigationInfo {
	headlight: boolean;
	type: string[];
	speed: number;
	avatarSize: number[];
	visibilityLimit: number;
	transitionType: string[];
	transitionTime: number;
	node?: X3DNode;
	[key: string]: unknown;
}

export interface X3DStats {
	shapes: number;
	points: number;
	triangles: number;
	lines: number;
	drawCalls: number;
	geometries: number;
	textures: number;
	/** Bytes of the vertex buffers, indices and textures the scene uploads. */
	gpuBytes: number;
}

export interface X3DResult {
	scene: Scene;
	/** Viewpoints in file order: the first bound one first. */
	cameras: Camera[];
	/** One clip per TimeSensor with routed interpolators. */
	animations: AnimationClip[];
	lights: Light[];
	background: X3DBackground | null;
	/** The bound Fog, also set as `scene.fog` (and passed on as `background` is). */
	fog: Fog | FogExp2 | null;
	navigationInfo: X3DNavigationInfo | null;
	/** Every node or field ignored or repaired, with file, line, column and node path. */
	warnings: Diagnostic[];
	metadata: Record<string, unknown>;
	stats: X3DStats;
	/** Adds X3D's headlight to a camera (when NavigationInfo.headlight is on, the default); returns it or null. */
	attachHeadlight(camera: Camera): DirectionalLight | null;
	/** The x3d-pack point octrees of the scene, streaming: call `update(camera, renderer)` on each per frame. */
	pointClouds: StreamingPointCloud[];
	/**
	 * Sets `scene.background` and `scene.fog` to the loaded scene's (the bound Background
	 * and Fog), which three.js draws only for the scene given to `renderer.render()`.
	 * `scene.add(result.scene)` does this by itself for a Scene without a background
	 * (fog) of its own; this overrides. Returns `scene`.
	 */
	applyEnvironment(scene: Scene): Scene;
}

/** The loader without node handlers: register the components a scene needs. */
export class X3DLoaderBase extends Loader<X3DResult> {
	constructor(manager?: LoadingManager);
	handlers: Map<string, NodeHandler>;
	options: X3DLoaderOptions;
	register(...handlers: Array<NodeHandler | NodeHandler[]>): this;
	unregister(typeName: string): this;
	handlerOf(typeName: string): NodeHandler | undefined;
	setOptions(options: Partial<X3DLoaderOptions>): this;
	setTextureLoader(loader: { loadAsync(url: string): Promise<Texture | ImageBitmap> }): this;
	load(
		url: string,
		onLoad: (result: X3DResult) => void,
		onProgress?: (event: ProgressEvent) => void,
		onError?: (error: unknown) => void,
	): void;
	loadAsync(url: string, onProgress?: (event: ProgressEvent) => void): Promise<X3DResult>;
	/** Parses X3D text or bytes (UTF-8, optionally gzipped); external resources load asynchronously. */
	parse(data: string | ArrayBuffer | Uint8Array, path?: string, url?: string): Promise<X3DResult>;
	parseDocument(text: string, url: string, diagnostics: Diagnostics): X3DDocument;
	buildScene(context: BuildContext): Promise<Group>;
	/** Stops loads under way: their streaming clouds stop fetching and free the GPU; the loads reject (AbortError). */
	abort(): this;
}

/** The loader with every supported node type registered. */
export class X3DLoader extends X3DLoaderBase {}

export const allHandlers: NodeHandler[];
export const coreHandlers: NodeHandler[];
export const groupingHandlers: NodeHandler[];
export const networkingHandlers: NodeHandler[];
export const navigationGroupHandlers: NodeHandler[];
export const shapeHandlers: NodeHandler[];
export const texturingHandlers: NodeHandler[];
export const renderingHandlers: NodeHandler[];
export const renderingPropertyHandlers: NodeHandler[];
export const geometry3DHandlers: NodeHandler[];
export const textHandlers: NodeHandler[];
export const pointSetHandlers: NodeHandler[];
export const lineSetHandlers: NodeHandler[];
export const triangleSetHandlers: NodeHandler[];
export const x3domHandlers: NodeHandler[];
export const navigationHandlers: NodeHandler[];
export const lightingHandlers: NodeHandler[];
export const environmentHandlers: NodeHandler[];
export const animationHandlers: NodeHandler[];

/**
 * Sets a Viewpoint camera's aspect so that X3D's fieldOfView spans the smaller
 * side of the viewport (vertical fov for landscape, horizontal for portrait).
 */
export function applyViewpointAspect<C extends PerspectiveCamera | OrthographicCamera>(
	camera: C,
	aspect: number,
): C;

/** An AnimationAction per X3D TimeSensor clip, looping or held at the end as its TimeSensor says. */
export function playX3DAnimations(
	mixer: AnimationMixer,
	result: X3DResult | AnimationClip[],
	options?: { play?: boolean | 'enabled' },
): AnimationAction[];

export function computeStats(root: Object3D): X3DStats;

/** X3D's LOD: a three.js LOD whose update(camera) picks the level by X3D's ranges, in local coordinates. */
export class X3DLOD extends LOD {
	readonly isX3DLOD: true;
	/** X3D's center, local coordinates. */
	center: Vector3;
	/** X3D's range: increasing distances, local units. */
	ranges: number[];
	forceTransitions: boolean;
	/** The level shown (X3D's level_changed), −1 before any. */
	level: number;
	setLevels(children: Object3D[], ranges: ArrayLike<number>): this;
	levelForDistance(distance: number): number;
	distanceTo(camera: Camera): number;
	showLevel(level: number): void;
}
/** An X3D sRGB colour as a three.js Color in the linear working space. */
export function colorFromX3D(rgb: ArrayLike<number>): Color;
export function linearColors(colors: ArrayLike<number>, components: 3 | 4): Float32Array;
export function srgbToLinear(c: number): number;
