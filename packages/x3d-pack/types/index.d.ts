// Types of x3d-pack's function API (see the package README).

/** A typed array an attribute may be held in. */
export type AttributeArray =
	| Int8Array
	| Uint8Array
	| Int16Array
	| Uint16Array
	| Int32Array
	| Uint32Array
	| Float32Array
	| Float64Array;

/** BinaryGeometry type names, as the X3D files write them. */
export type AttributeType =
	'Int8' | 'Uint8' | 'Int16' | 'Uint16' | 'Int32' | 'Uint32' | 'Float32' | 'Float64';

/** Points in memory, packed like a file. */
export interface PointsInput {
	/** x y z per point, in the cloud's own (georeferenced) units; float64 keeps big offsets exact. */
	positions: Float64Array | Float32Array | ArrayLike<number>;
	/** r g b per point: sRGB bytes (0–255), or 16-bit values (scaled as for LAS). */
	colors?: Uint8Array | Uint16Array;
	/** nx ny nz per point (written as BinaryGeometry's Int8 normals). */
	normals?: Float32Array;
	/** Extra per-point values, by name: a typed array of 1–4 values per point (components inferred), or with components given. */
	attributes?: Record<string, AttributeArray | { array: AttributeArray; components?: number }>;
	/** Kept as metadata, as for LAS files. */
	crs?: { wkt?: string; geoKeys?: number[] };
}

export interface PackProgress {
	phase: 'decode' | 'build';
	done: number;
	total: number;
}

export interface PackOptions {
	/** The output folder: empty, or an earlier x3d-pack output of the same name (replaced, the root scene last). */
	output: string;
	/** 'octree' (default): LOD + Inline of BinaryGeometry nodes; 'single': one level-ordered BinaryGeometry. */
	layout?: 'octree' | 'single';
	/** The root scene's file name without .x3d (default: the input's name, or 'cloud'). */
	name?: string;
	title?: string;
	/** Also write <name>.html, an X3DOM page showing the scene. */
	html?: boolean;
	/** Octree levels per X3D file (default 4): deeper levels go into h/<node>.x3d, Inline'd. */
	hierarchyStep?: number;
	/** Extra attributes to keep: 'all' (default), 'none', or names. */
	attributes?: 'all' | 'none' | string[];
	/** Text input: what each column is (x y z r g b nx ny nz intensity …, '-' to skip, 'name:Type'). */
	columns?: string[];
	/** Text input: the column separator (default: found from the first data line). */
	delimiter?: string;
	/** Text input: lines before the points. */
	skipLines?: number;
	/** Worker threads (default: one per core). */
	workers?: number;
	/** Where spill files go (default: the system's temporary folder); removed at the end. */
	tempDir?: string;
	/** A progress bar on stderr (true) or on a stream. */
	progress?: boolean | { write(text: string): unknown };
	onProgress?: (progress: PackProgress) => void;
	/** Stops the run: the promise rejects with an AbortError and nothing is written. */
	signal?: AbortSignal;
	/** Points per first-pass bucket (default 250,000): the unit of parallel work. */
	bucketPoints?: number;
	/** Largest bucket a worker loads (default 500,000; larger ones are split first): bounds memory (a worker needs about three times the bucket's rows plus its value columns plus 87 bytes per point, about 220 bytes for LAS format 3). */
	maxBucketPoints?: number;
	/** A subtree of at most this many points is one leaf node (default 8192). */
	leafPoints?: number;
	/** An inner node keeps, whole, the points of an octant whose child would hold fewer than this many (default leafPoints / 8, 1024): no node of a few points, each a request for a loader. */
	minChildPoints?: number;
	/** Points per decoded chunk for LAS and in-memory input. */
	chunkPoints?: number;
	/** Time each step of the workers (PackResult.stageTimes): for finding where a run's time goes. */
	stageTimes?: boolean;
}

export interface PackResult {
	/** Path of the root scene (<output>/<name>.x3d). */
	scene: string;
	html?: string;
	points: number;
	nodes: number;
	/** Hierarchy chunks (h/*.x3d). */
	chunks: number;
	/** The deepest node's depth. */
	depth: number;
	/** Root spacing (octree; halves per level) or the finest level's (single), input units. */
	spacing: number;
	/** The float64 Transform translation: the survey's big offset. */
	origin: [number, number, number];
	/** The root cube in the Transform's (local) coordinates. */
	cube: { min: [number, number, number]; size: number };
	/** Largest |decoded − input| over every point and axis, in input units. */
	quantizationError: number;
	/** How 16-bit colour fields were read: as bytes, their high byte, or scaled. */
	colorRule?: 'byte' | 'high' | 'scale';
	attributes: { name: string; type: AttributeType; components: number }[];
	crs: { wkt?: string; geoKeys?: number[]; geoDoubleParams?: number[]; geoAsciiParams?: string };
	/** What was read differently from what the input holds (waveforms ignored, bytes skipped, …). */
	notes: string[];
	/** Points of the largest bucket one worker loaded whole (at most `maxBucketPoints`, but for duplicates at the deepest depth). */
	largestBucket: number;
	seconds: { decode: number; build: number; total: number };
	/** With PackOptions.stageTimes: seconds per step of the workers, summed over them. */
	stageTimes?: Record<string, number>;
}

/**
 * Packs a point cloud file (LAS, LAZ, COPC, PLY, XYZ/CSV/TXT) or points in
 * memory into point-octree X3D (docs/point-octree.md).
 */
export function pack(input: string | PointsInput, options: PackOptions): Promise<PackResult>;

/** An error about the input, naming the file and the byte offset or line. */
export class InputError extends Error {
	readonly file: string;
	readonly byte?: number;
	readonly line?: number;
}

/** Reads what an input file says about itself (header, schema, CRS) without decoding its points. */
export function openInput(
	path: string,
	options?: { columns?: string[]; delimiter?: string; skipLines?: number },
): Promise<{
	kind: 'las' | 'laz' | 'copc' | 'ply' | 'text';
	file: string;
	pointCount: number;
	bounds: { min: number[]; max: number[] } | null;
	schema: {
		color: boolean;
		normal: boolean;
		attributes: { name: string; type: AttributeType; components: number }[];
	};
	crs: { wkt?: string; geoKeys?: number[] };
	notes: string[];
}>;
