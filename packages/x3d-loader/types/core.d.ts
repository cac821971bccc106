// The three.js-free core: X3D text to a tree of typed X3D nodes.

export type FieldType =
	| 'SFBool'
	| 'SFInt32'
	| 'SFFloat'
	| 'SFDouble'
	| 'SFTime'
	| 'SFString'
	| 'SFImage'
	| 'SFNode'
	| 'SFVec2f'
	| 'SFVec3f'
	| 'SFVec4f'
	| 'SFVec2d'
	| 'SFVec3d'
	| 'SFVec4d'
	| 'SFColor'
	| 'SFColorRGBA'
	| 'SFRotation'
	| 'SFMatrix3f'
	| 'SFMatrix4f'
	| 'SFMatrix3d'
	| 'SFMatrix4d'
	| 'MFBool'
	| 'MFInt32'
	| 'MFFloat'
	| 'MFDouble'
	| 'MFTime'
	| 'MFString'
	| 'MFNode'
	| 'MFImage'
	| 'MFVec2f'
	| 'MFVec3f'
	| 'MFVec4f'
	| 'MFVec2d'
	| 'MFVec3d'
	| 'MFVec4d'
	| 'MFColor'
	| 'MFColorRGBA'
	| 'MFRotation'
	| 'MFMatrix3f'
	| 'MFMatrix4f';

export interface SFImage {
	width: number;
	height: number;
	components: number;
	pixels: Uint32Array;
}

/** A parsed field value: SF vectors are arrays, MF numeric fields typed arrays. */
export type FieldValue =
	| boolean
	| number
	| string
	| number[]
	| boolean[]
	| string[]
	| Float32Array
	| Float64Array
	| Int32Array
	| SFImage
	| X3DNode
	| X3DNode[]
	| null;

export interface FieldDeclaration {
	readonly name: string;
	readonly type: FieldType;
	readonly value: FieldValue;
	/** The declared range ('[0,1]', '(0,∞)'), checked where the field is parsed. */
	readonly range: {
		min: number;
		max: number;
		minOpen: boolean;
		maxOpen: boolean;
		text: string;
	} | null;
}

export interface NodeTypeSpec {
	component: string;
	containerField?: string;
	/** name → [type, default, range as X3D writes it: "[0,1]", "(0,∞)"] */
	fields?: Record<string, [FieldType, FieldValue?, string?]>;
	/**
	 * Legacy or X3DOM names of declared fields: the field's name (same type), or an
	 * alias of another type, converted into the field where the attributes are parsed.
	 */
	aliases?: Record<string, string | FieldAliasSpec>;
}

/**
 * A legacy field name of another type (the draft's MFFloat `pointSizeAttenuation` for
 * SFVec3f `attenuation`). The parser reads the value as `type` and hands it to `convert`;
 * the declared field, when the file also sets it, wins (a warning says so if they differ),
 * and a malformed alias value is reported and ignored.
 */
export interface FieldAliasSpec {
	field: string;
	type: FieldType;
	/** The alias's parsed value as a value of the field; `report` warns, positioned on the node. */
	convert(
		value: FieldValue,
		fieldDefault: FieldValue,
		report: (message: string) => void,
	): FieldValue;
}

/** A declared alias of another type (see FieldAliasSpec). */
export interface FieldAlias {
	readonly name: string;
	readonly type: FieldType;
	readonly field: FieldDeclaration;
	convert: FieldAliasSpec['convert'];
}

/** A node type: name, X3D component, default containerField and declared fields. */
export class NodeType {
	constructor(name: string, spec: NodeTypeSpec);
	readonly name: string;
	readonly component: string;
	readonly containerField: string;
	readonly fields: Map<string, FieldDeclaration>;
	readonly defaults: Record<string, FieldValue>;
	/** The declared field for an attribute name, case-insensitive, aliases included. */
	field(name: string): FieldDeclaration | undefined;
	/** An alias of another type for an attribute name, case-insensitive. */
	alias(name: string): FieldAlias | undefined;
}

export function defineNode(name: string, spec: NodeTypeSpec): NodeType;

export interface SourcePosition {
	url: string;
	line?: number;
	column?: number;
}

/** One node of a parsed scene. `fields` holds every declared field (defaults from the prototype). */
export class X3DNode {
	constructor(type: NodeType | null, typeName: string);
	readonly nodeType: NodeType | null;
	type: string;
	fields: Record<string, any>;
	def: string;
	containerField: string;
	/** Attributes of an unknown node type, as text. */
	attributes: Record<string, string> | null;
	source: SourcePosition | null;
	parent: X3DNode | null;
	readonly known: boolean;
	/** Whether the file set this field. */
	has(fieldName: string): boolean;
	/** The nodes of an SFNode or MFNode field, as an array. */
	nodes(fieldName: string): X3DNode[];
	childNodes(): IterableIterator<X3DNode>;
	readonly label: string;
	readonly path: string;
}

export class NodeRegistry implements Iterable<NodeType> {
	constructor(types?: NodeType[]);
	add(...types: Array<NodeType | NodeType[]>): this;
	get(name: string): NodeType | undefined;
	has(name: string): boolean;
	readonly size: number;
	[Symbol.iterator](): Iterator<NodeType>;
}

export interface Diagnostic {
	severity: 'warning' | 'error';
	message: string;
	url: string;
	line?: number;
	column?: number;
	/** The node's type and DEF name, e.g. `Transform "Arm"`. */
	node?: string;
	/** The node's path from the scene root. */
	path?: string;
	field?: string;
	toString(): string;
}

export class Diagnostics {
	constructor(options?: { strict?: boolean; onWarning?: (diagnostic: Diagnostic) => void });
	strict: boolean;
	list: Diagnostic[];
	report(node: X3DNode | null, message: string, where?: Partial<Diagnostic>): Diagnostic;
	warn(node: X3DNode | null, message: string, where?: Partial<Diagnostic>): Diagnostic;
	error(node: X3DNode | null, message: string, where?: Partial<Diagnostic>): Diagnostic;
}

export class X3DLoadError extends Error {
	constructor(diagnostic: Partial<Diagnostic>);
	diagnostic: Partial<Diagnostic>;
}

export function formatDiagnostic(diagnostic: Partial<Diagnostic>): string;

export interface Route {
	fromNode: string;
	fromField: string;
	toNode: string;
	toField: string;
	source: SourcePosition;
}

export interface X3DScene {
	root: X3DNode;
	routes: Route[];
	defs: Map<string, X3DNode>;
	url: string;
}

export interface X3DDocument {
	url: string;
	isPage: boolean;
	version: string;
	profile: string;
	meta: Record<string, string>;
	components: { name: string; level: number }[];
	units: { category: string; name: string; conversionFactor: number }[];
	scenes: X3DScene[];
	diagnostics: Diagnostics;
}

export interface ParseOptions {
	url?: string;
	/** Node types that type the fields (default: every node type the package declares). */
	registry?: NodeRegistry;
	diagnostics?: Diagnostics;
	/** Read every <x3d> element of a page, not only the first. */
	allScenes?: boolean;
	strict?: boolean;
	/** Elements nested deeper are left out, with an error diagnostic (default 256). */
	maxDepth?: number;
	/** Elements after this many are left out with what they hold, with a warning (default 100,000). */
	maxElements?: number;
}

export function parseX3D(text: string, options?: ParseOptions): X3DDocument;

export function parseFieldValue(
	type: FieldType,
	text: string,
	report: (message: string) => void,
	fallback?: FieldValue,
	start?: number,
	end?: number,
): FieldValue;
export function parseMFString(text: string, report?: (message: string) => void): string[];
export function componentsOf(type: FieldType): number;
export function isNodeType(type: FieldType): boolean;
export const FIELD_TYPES: Set<FieldType>;
export function scanNumbers<
	T extends Float32ArrayConstructor | Float64ArrayConstructor | Int32ArrayConstructor,
>(
	text: string,
	start: number,
	end: number,
	ArrayType: T,
	onBadToken?: (token: string, offset: number, count: number) => void,
): InstanceType<T>;
export function decodeEntities(text: string): string;

export class SourceText {
	constructor(text: string, options?: { url?: string; allScenes?: boolean });
	readonly text: string;
	readonly compact: string;
	readonly isPage: boolean;
	position(offset: number): { line: number; column: number };
}

// Node types, by X3D component.
export const MetadataBoolean: NodeType,
	MetadataDouble: NodeType,
	MetadataFloat: NodeType,
	MetadataInteger: NodeType,
	MetadataSet: NodeType,
	MetadataString: NodeType,
	WorldInfo: NodeType;
export const Group: NodeType, Transform: NodeType, Switch: NodeType, StaticGroup: NodeType;
export const Inline: NodeType, Anchor: NodeType;
export const Viewpoint: NodeType,
	OrthoViewpoint: NodeType,
	NavigationInfo: NodeType,
	Billboard: NodeType,
	Collision: NodeType;
export const Shape: NodeType,
	Appearance: NodeType,
	Material: NodeType,
	UnlitMaterial: NodeType,
	PhysicalMaterial: NodeType,
	TwoSidedMaterial: NodeType,
	PointProperties: NodeType,
	LineProperties: NodeType,
	FillProperties: NodeType;
export const ImageTexture: NodeType,
	PixelTexture: NodeType,
	TextureTransform: NodeType,
	TextureCoordinate: NodeType,
	TextureProperties: NodeType;
export const Coordinate: NodeType,
	CoordinateDouble: NodeType,
	Color: NodeType,
	ColorRGBA: NodeType,
	Normal: NodeType,
	PointSet: NodeType,
	IndexedLineSet: NodeType,
	LineSet: NodeType,
	IndexedTriangleSet: NodeType,
	TriangleSet: NodeType,
	IndexedTriangleStripSet: NodeType,
	IndexedTriangleFanSet: NodeType,
	TriangleStripSet: NodeType,
	TriangleFanSet: NodeType;
export const Box: NodeType,
	Cone: NodeType,
	Cylinder: NodeType,
	Sphere: NodeType,
	IndexedFaceSet: NodeType,
	ElevationGrid: NodeType;
export const DirectionalLight: NodeType, PointLight: NodeType, SpotLight: NodeType;
export const Background: NodeType, Fog: NodeType;
export const TimeSensor: NodeType;
export const PositionInterpolator: NodeType,
	PositionInterpolator2D: NodeType,
	OrientationInterpolator: NodeType,
	ScalarInterpolator: NodeType,
	ColorInterpolator: NodeType,
	CoordinateInterpolator: NodeType,
	NormalInterpolator: NodeType;
export const BinaryGeometry: NodeType;

export const coreNodes: NodeType[];
export const groupingNodes: NodeType[];
export const networkingNodes: NodeType[];
export const navigationNodes: NodeType[];
export const shapeNodes: NodeType[];
export const texturingNodes: NodeType[];
export const renderingNodes: NodeType[];
export const geometry3DNodes: NodeType[];
export const lightingNodes: NodeType[];
export const environmentalEffectsNodes: NodeType[];
export const timeNodes: NodeType[];
export const interpolationNodes: NodeType[];
export const x3domNodes: NodeType[];
export const allNodeTypes: NodeType[];
