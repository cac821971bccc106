// The loader's limits: how much a scene may ask for before the loader stops
// giving it more. Each has a name (a loader option) and a default; exceeding one
// is a positioned warning and the rest of the scene loads, or, where nothing
// sensible remains (a scene nested too deep to parse, a file too big to read),
// an X3DLoadError. None of them is reached by ordinary content.

const MiB = 1024 * 1024;

export const DEFAULT_LIMITS = Object.freeze({
	/** Element nesting depth; deeper elements are left out before the XML parser sees them. */
	maxDepth: 256,
	/** Elements read from one file; later ones are left out before the XML parser sees them (its time and memory grow with them). */
	maxElements: 100_000,
	/** Inline files loaded in one scene, all levels together. */
	maxInlines: 256,
	/** Inlines inside Inlines. */
	maxInlineDepth: 32,
	/** three.js objects built, counting every USE and repeated Inline as the copies it makes. */
	maxObjects: 20_000,
	/** Vertices of one Sphere, Cone or Cylinder (X3DOM's subdivision fields). */
	maxPrimitiveVertices: 100_000,
	/** Corners of one concave polygon (triangulating one costs up to corners²; convex ones cost corners). */
	maxConcavePolygonVertices: 10_000,
	/** Pixels of one texture (PixelTexture, and images once decoded). */
	maxTexturePixels: 8192 * 8192,
	/** Bytes of one fetched file. */
	maxFileBytes: 1024 * MiB,
	/** Bytes one gzip stream may inflate to (a scene, a BinaryGeometry buffer). */
	maxInflatedBytes: 512 * MiB,
	/** How many times its own size a gzip stream may inflate to (gzip bombs inflate ~1000×). */
	maxInflateRatio: 100,
	/** Milliseconds a fetch may take before it is abandoned. */
	fetchTimeout: 30_000,
});

/** The limit `name` of a loader's options (its default when not set). */
export const limitOf = (options, name) => options?.[name] ?? DEFAULT_LIMITS[name];
