// A point octree (docs/point-octree.md) drawn under a point budget: per frame
// `update(camera, renderer)` chooses nodes by projected size (select.js), draws
// a prefix of the last one so the budget holds to the point, fetches what the
// view wants (a few nodes and bytes in flight, hierarchy chunks on demand),
// makes a few fetched nodes visible per frame (each first draw is an upload),
// and evicts the least recently drawn nodes when GPU bytes pass the memory
// budget. Every node is a THREE.Points of the node's raw Int16 positions and
// Uint8 sRGB colours (9 bytes a point), its dequantisation in its matrix, all
// sharing one material.
import {
	BufferAttribute,
	BufferGeometry,
	Frustum,
	Group,
	Matrix4,
	Points,
	Sphere,
	Vector2,
	Vector3,
	Box3,
} from 'three';
import { prefixSpacing, readContents, NODE_SET, metadataSet } from './format.js';
import { localView, selectNodes } from './select.js';

const MiB = 1024 * 1024;

/** Tuning of a cloud; each is also a property of it. */
export const STREAMING_DEFAULTS = Object.freeze({
	/** Points drawn per frame at most (Potree's default). */
	pointBudget: 1_000_000,
	/** GPU bytes of node buffers kept at most; the least recently drawn go first. */
	memoryBudget: 256 * MiB,
	/** Nodes whose bounding sphere projects to a smaller radius (CSS px) are not drawn; the root always is. */
	minNodePixels: 50,
	/** Nodes being fetched at once. */
	maxRequests: 4,
	/** Bytes being fetched at once (a bigger node still goes alone). */
	maxBytesInFlight: 16 * MiB,
	/** Fetched nodes drawn for the first time (uploaded) per update. */
	maxUploadsPerFrame: 2,
	/** Splat sizes follow the spacing of the finest level drawn (PointPropertiesMaterial's densitySize). */
	densitySize: false,
	/** Extra attribute buffers to fetch, by name (none are drawn by the built-in materials). */
	attributes: Object.freeze([]),
});

/** Bytes of one value of the types x3d-pack writes. */
const TYPE_BYTES = {
	int8: 1,
	uint8: 1,
	int16: 2,
	uint16: 2,
	int32: 4,
	uint32: 4,
	float32: 4,
	float64: 8,
};
const TYPED_ARRAYS = {
	int8: Int8Array,
	uint8: Uint8Array,
	int16: Int16Array,
	uint16: Uint16Array,
	int32: Int32Array,
	uint32: Uint32Array,
	float32: Float32Array,
	float64: Float64Array,
};

const _size = new Vector2();
const _matrix = new Matrix4();

export class StreamingPointCloud extends Group {
	/**
	 * @param {object} o
	 * @param {import('./format.js').PackInfo} o.info
	 * @param {import('./format.js').OctreeNode} o.root
	 * @param {import('three').Material & { isPointPropertiesMaterial?: boolean, densitySize?: boolean, setDensityTree?: (tree: unknown, cubeFromWorld: import('three').Matrix4) => void }} o.material
	 *   owned by the cloud (disposed with it)
	 * @param {{ fetch: (url: string, type?: string) => Promise<ArrayBuffer | string>, abort: () => void }} o.fetcher
	 * @param {(node: object | null, message: string, field?: string) => void} o.warn
	 * @param {(text: string, url: string) => import('../../core/node.js').X3DNode | null} o.readChunk  a chunk's Group
	 * @param {(url: string, base: string) => string} o.resolve  a chunk's URLs against the chunk
	 * @param {Partial<typeof STREAMING_DEFAULTS>} [o.options]
	 * @param {boolean} [o.keepData]  keep the CPU arrays after upload
	 */
	constructor({
		info,
		root,
		material,
		fetcher,
		warn,
		readChunk,
		resolve,
		options = {},
		keepData = false,
	}) {
		super();
		this.isStreamingPointCloud = true;
		this.type = 'StreamingPointCloud';
		this.info = info;
		this.root = root;
		/** One material for every node. */
		this.material = material;
		this.fetcher = fetcher;
		this.warn = warn;
		this.readChunk = readChunk;
		this.resolve = resolve;
		this.keepData = keepData;
		const settings = { ...STREAMING_DEFAULTS, ...pick(options, Object.keys(STREAMING_DEFAULTS)) };
		this.pointBudget = settings.pointBudget;
		this.memoryBudget = settings.memoryBudget;
		this.minNodePixels = settings.minNodePixels;
		this.maxRequests = settings.maxRequests;
		this.maxBytesInFlight = settings.maxBytesInFlight;
		this.maxUploadsPerFrame = settings.maxUploadsPerFrame;
		this.densitySize = settings.densitySize;
		/** @type {string[]} */
		this.attributes = [...settings.attributes];
		this.frame = 0;
		this.disposed = false;
		/** Nodes with a THREE.Points (fetched; on the GPU once drawn). */
		this.resident = new Set();
		this.inFlight = new Set();
		this.bytesInFlight = 0;
		this.residentBytes = 0;
		this.failedNodes = 0;
		this.memoryLimited = false;
		/** What the last update drew: { node, count }[]. */
		this.drawn = [];
		this.frustum = new Frustum();
		this.cubeFromLocal = new Matrix4()
			.makeScale(1 / root.cube.size, 1 / root.cube.size, 1 / root.cube.size)
			.multiply(
				new Matrix4().makeTranslation(-root.cube.min[0], -root.cube.min[1], -root.cube.min[2]),
			);
	}

	/** Splat sizes from the drawn levels' spacing (needs a PointPropertiesMaterial, e.g. a PointProperties in the Appearance). */
	get densitySize() {
		return Boolean(this.material?.isPointPropertiesMaterial && this.material.densitySize);
	}
	set densitySize(value) {
		if (this.material?.isPointPropertiesMaterial) this.material.densitySize = Boolean(value);
	}

	/** Points drawn in the last update, nodes resident, totals and bytes. */
	get stats() {
		let shown = 0;
		for (const { count } of this.drawn) shown += count;
		let loaded = 0;
		let gpuBytes = 0;
		for (const node of this.resident) {
			loaded += node.count;
			if (node.state === 'resident') gpuBytes += node.bytes;
		}
		return {
			budget: this.pointBudget,
			shown,
			loaded,
			total: this.info.points,
			nodesShown: this.drawn.length,
			nodesLoaded: this.resident.size,
			nodesFailed: this.failedNodes,
			gpuBytes,
			bytes: this.residentBytes,
			memoryBudget: this.memoryBudget,
			requests: this.inFlight.size,
			bytesInFlight: this.bytesInFlight,
			loading: this.loading,
			memoryLimited: this.memoryLimited,
		};
	}

	/** True while nodes the view wants are being fetched or wait for their upload. */
	get loading() {
		if (this.disposed) return false;
		if (this.inFlight.size > 0) return true;
		for (const node of this.resident)
			if (node.state === 'ready' && node.wantedAt === this.frame) return true;
		return false;
	}

	/** Fetches the root node (the first frame needs it alone); resolves when it is in or has failed. */
	async loadRoot() {
		if (this.root.state === undefined) await this.#load(this.root);
	}

	/**
	 * Chooses, shows and fetches nodes for this camera; call once per frame before rendering.
	 * @param {import('three').Camera} camera
	 * @param {import('three').WebGLRenderer | { getSize(target: Vector2): Vector2 }} renderer  for the viewport height
	 */
	update(camera, renderer) {
		if (this.disposed) return this.stats;
		this.frame++;
		camera.updateMatrixWorld();
		this.updateWorldMatrix(true, false);
		const height = renderer ? renderer.getSize(_size).y : 720;
		const view = localView(camera, this, height, this.frustum, _matrix);
		let uploads = 0;
		const state = (node) => {
			if (node.state === 'failed') return 'failed';
			if (node.state === 'resident') return 'ready';
			if (node.state === 'ready') {
				node.wantedAt = this.frame;
				if (uploads < this.maxUploadsPerFrame) {
					uploads++;
					return 'ready';
				}
			}
			return 'missing';
		};
		const selection = selectNodes(this.root, view, {
			budget: Math.max(0, this.pointBudget),
			minNodePixels: this.minNodePixels,
			state,
		});
		this.#show(selection.drawn);
		if (this.densitySize) this.#updateDensityTree(selection.drawn, view.scale);
		for (const node of selection.wanted) {
			node.lastUsed = this.frame;
			if (node.state === undefined && !this.#request(node)) break;
		}
		this.#evict(0);
		return this.stats;
	}

	#show(drawn) {
		for (const { node } of this.drawn) node.points && (node.points.visible = false);
		for (const { node, count } of drawn) {
			node.state = 'resident';
			node.lastUsed = this.frame;
			node.points.visible = true;
			node.points.geometry.setDrawRange(0, count);
		}
		this.drawn = drawn;
	}

	/**
	 * The drawn nodes as PointPropertiesMaterial's density tree: spacings in world units
	 * (the splats close the drawn level's gaps), and growths (the splats grow no more than
	 * the drawn points are sparser than the whole cloud's, so that the full draw's look is
	 * kept: a node drawn whole where nothing finer exists keeps PointProperties' size).
	 */
	#updateDensityTree(drawn, scale) {
		const entries = new Map();
		const drawnCount = new Map();
		const entryOf = (node, spacing) => {
			let entry = entries.get(node);
			if (!entry) {
				entry = { octant: node.octant, spacing, children: [] };
				entries.set(node, entry);
				if (node.parent) {
					// A skipped (failed) ancestor takes the spacing of what is drawn around it.
					const parentEntry = entries.get(node.parent) ?? entryOf(node.parent, spacing);
					parentEntry.children.push(entry);
				}
			}
			return entry;
		};
		for (const { node, count } of drawn) {
			drawnCount.set(node, count);
			// A prefix is as fine as its finest whole sub-level; around it, the parent's points are drawn too.
			let spacing = (count >= node.count ? node.spacing : prefixSpacing(node, count)) * scale;
			const around = node.parent && entries.get(node.parent)?.spacing;
			if (around) spacing = Math.min(spacing, around);
			if (!Number.isFinite(spacing)) spacing = 2 * node.levelSpacing[0] * scale;
			entryOf(node, spacing).spacing = spacing;
		}
		const root = entries.get(this.root);
		if (root) addGrowths(this.root, root, entries, drawnCount, { whole: 0, drawn: 0 });
		_matrix.copy(this.matrixWorld).invert();
		this.material.setDensityTree?.(root ?? { spacing: 0 }, _matrix.premultiply(this.cubeFromLocal));
	}

	/** Starts fetching a node if the limits allow; false when no more may start this frame. */
	#request(node) {
		if (this.inFlight.size >= this.maxRequests) return false;
		const bytes = this.#estimatedBytes(node);
		if (this.inFlight.size > 0 && this.bytesInFlight + bytes > this.maxBytesInFlight) return false;
		if (!this.#makeRoom(bytes)) {
			this.memoryLimited = true;
			return false;
		}
		this.memoryLimited = false;
		this.#load(node);
		return true;
	}

	#estimatedBytes(node) {
		const geometry = node.geometry ?? this.root.geometry;
		let perPoint = 6 + (geometry?.color ? 3 : 0);
		// What is fetched: every attribute of a file that holds one asked for (version 2: one file).
		const files = new Set(this.attributes.map((name) => geometry?.attributes[name]?.url));
		for (const attribute of Object.values(geometry?.attributes ?? {}))
			if (files.has(attribute.url))
				perPoint += (TYPE_BYTES[String(attribute.type).toLowerCase()] ?? 4) * attribute.components;
		return node.count * perPoint;
	}

	/** Evicts nodes not drawn in this frame, least recently drawn first, until `bytes` more fit. */
	#makeRoom(bytes) {
		return this.#evict(bytes);
	}

	#evict(bytes) {
		if (this.residentBytes + this.bytesInFlight + bytes <= this.memoryBudget) return true;
		const candidates = [...this.resident]
			.filter((node) => node.lastUsed !== this.frame && node !== this.root)
			.sort((a, b) => (a.lastUsed ?? 0) - (b.lastUsed ?? 0));
		for (const node of candidates) {
			this.#unload(node);
			this.dispatchEvent(/** @type {any} */ ({ type: 'nodeevict', node }));
			if (this.residentBytes + this.bytesInFlight + bytes <= this.memoryBudget) return true;
		}
		return false;
	}

	#unload(node) {
		node.points.geometry.dispose();
		this.remove(node.points);
		node.points = null;
		node.state = undefined;
		this.resident.delete(node);
		this.residentBytes -= node.bytes;
		node.bytes = 0;
	}

	async #load(node) {
		node.state = 'loading';
		const estimate = this.#estimatedBytes(node);
		this.inFlight.add(node);
		this.bytesInFlight += estimate;
		try {
			if (node.chunk) await this.#loadChunk(node);
			const geometry = await this.#fetchGeometry(node);
			if (this.disposed) return geometry.dispose();
			const points = new Points(geometry, this.material);
			points.name = node.name;
			points.matrixAutoUpdate = false;
			points.matrix.copy(dequantisation(node.geometry));
			points.visible = false;
			points.userData.octreeNode = node.name;
			this.add(points);
			node.points = points;
			node.bytes = geometryBytes(geometry);
			node.state = 'ready';
			this.resident.add(node);
			this.residentBytes += node.bytes;
			if (!this.keepData) releaseAfterUpload(geometry);
			this.dispatchEvent(/** @type {any} */ ({ type: 'nodeload', node }));
		} catch (error) {
			if (this.disposed) return;
			node.state = 'failed';
			this.failedNodes++;
			this.warn(
				node.geometry?.node ?? node.element,
				`octree node ${node.name} skipped: ${error?.message ?? error}`,
			);
			this.dispatchEvent(/** @type {any} */ ({ type: 'nodeerror', node, error }));
		} finally {
			this.inFlight.delete(node);
			this.bytesInFlight -= estimate;
		}
	}

	/** Fetches an Inline'd hierarchy chunk and reads the node's contents and children from it. */
	async #loadChunk(node) {
		const failures = [];
		for (const url of node.chunk.urls) {
			let text;
			try {
				text = await this.fetcher.fetch(url, 'text');
			} catch (error) {
				failures.push(`${url}: ${error?.message ?? error}`);
				continue;
			}
			const group = this.readChunk(/** @type {string} */ (text), url);
			if (!group || !metadataSet(group, NODE_SET))
				throw new Error(`hierarchy chunk ${url} holds no Group with ${NODE_SET} metadata`);
			readContents(node, group, (relative) => this.resolve(relative, url));
			return;
		}
		throw new Error(`hierarchy chunk not loaded (${failures.join('; ')})`);
	}

	/** The node's buffers (positions, colours, the extra attributes asked for), checked against its counts. */
	async #fetchGeometry(node) {
		const g = node.geometry;
		if (!g) throw new Error('no Shape with a BinaryGeometry');
		if (!g.coord) throw new Error('no coord URL');
		if (String(g.coord.type).toLowerCase() !== 'int16')
			throw new Error(`coordType ${g.coord.type}: x3d-pack octrees hold Int16 coordinates`);
		if (g.color && String(g.color.type).toLowerCase() !== 'uint8')
			throw new Error(`colorType ${g.color.type}: x3d-pack octrees hold Uint8 colours`);
		if (g.vertexCount !== node.count)
			throw new Error(`vertexCount ${g.vertexCount} but levelCounts ends at ${node.count}`);
		const extra = this.attributes.filter((name) => g.attributes[name]);
		// A file of several attributes (format version 2: one per node) is fetched once.
		const files = [...new Set(extra.map((name) => g.attributes[name].url))];
		const [coord, color, ...fetched] = await Promise.all([
			this.fetcher.fetch(g.coord.url),
			g.color ? this.fetcher.fetch(g.color.url) : null,
			...files.map((url) => this.fetcher.fetch(url)),
		]);
		const buffers = new Map(files.map((url, i) => [url, fetched[i]]));
		const geometry = new BufferGeometry();
		geometry.setAttribute(
			'position',
			new BufferAttribute(typed(coord, Int16Array, node.count * 3, g.coord.url), 3, true),
		);
		if (color)
			geometry.setAttribute(
				'color',
				new BufferAttribute(typed(color, Uint8Array, node.count * 3, g.color.url), 3, true),
			);
		for (const name of extra) {
			const { type, components, url, offset, stride, written } = g.attributes[name];
			const ArrayType = TYPED_ARRAYS[String(type).toLowerCase()];
			if (!ArrayType) throw new Error(`attribute ${name}: unknown type ${type}`);
			const length = node.count * components;
			const tight = components * ArrayType.BYTES_PER_ELEMENT;
			let values;
			if (offset === 0 && stride === 0) values = typed(buffers.get(url), ArrayType, length, url);
			else if (stride !== tight || offset % ArrayType.BYTES_PER_ELEMENT)
				throw new Error(
					`attribute ${name} '${written}': x3d-pack blocks are tight (stride ${tight}) and aligned`,
				);
			else values = block(buffers.get(url), ArrayType, offset, length, url);
			geometry.setAttribute(name, new BufferAttribute(values, components));
		}
		// In the attribute's space the points fill [−½, ½]³ (quantised over their own box).
		geometry.boundingBox = new Box3(
			new Vector3(-0.5001, -0.5001, -0.5001),
			new Vector3(0.5001, 0.5001, 0.5001),
		);
		geometry.boundingSphere = new Sphere(new Vector3(), 0.8662);
		return geometry;
	}

	/** Stops fetching, frees every node's GPU buffers and the material. */
	dispose() {
		if (this.disposed) return;
		this.disposed = true;
		this.fetcher.abort();
		for (const node of [...this.resident]) this.#unload(node);
		this.drawn = [];
		this.material.dispose();
		this.dispatchEvent({ type: 'dispose' });
	}
}

/**
 * Growths of the density tree, top down. In a node's cube the whole cloud has the
 * node's subtree and its ancestors' share of points there, the drawn points are
 * the node's drawn ones and the same share of its ancestors' drawn ones; a
 * survey is a surface, so spacing goes as 1 / √points and the growth is
 * √(whole / drawn). An ancestor's points are shared among its children as its
 * descendants are (subtreePoints). A child not drawn gets an entry of its own
 * (its region has its subtree's points besides the drawn ones), so a node drawn
 * whole keeps growth 1 where it has no children.
 * @param {{ whole: number, drawn: number }} above  the ancestors' points in the node's cube
 */
function addGrowths(node, entry, entries, drawnCount, above) {
	const whole = above.whole + node.count;
	const drawn = above.drawn + (drawnCount.get(node) ?? 0); // nothing of a skipped (failed) node
	entry.growth = growthOf(whole, drawn);
	const below = node.subtreePoints - node.count;
	if (!(below > 0)) return;
	for (const child of node.children) {
		const share = child.subtreePoints / below;
		const childAbove = { whole: whole * share, drawn: drawn * share };
		const childEntry = entries.get(child);
		if (childEntry) addGrowths(child, childEntry, entries, drawnCount, childAbove);
		else
			entry.children.push({
				octant: child.octant,
				spacing: entry.spacing,
				growth: growthOf(childAbove.whole + child.subtreePoints, childAbove.drawn),
			});
	}
}

/** √(whole / drawn) points (surface spacings), ≥ 1; 0 (no limit) when unknown or nothing is drawn. */
function growthOf(whole, drawn) {
	if (!(drawn > 0) || !Number.isFinite(whole)) return 0;
	return Math.max(1, Math.sqrt(whole / drawn));
}

function typed(buffer, ArrayType, length, url) {
	if (
		!(buffer instanceof ArrayBuffer) ||
		buffer.byteLength !== length * ArrayType.BYTES_PER_ELEMENT
	)
		throw new Error(
			`${url} has ${buffer?.byteLength ?? 0} bytes, not ${length * ArrayType.BYTES_PER_ELEMENT} (${length} ${ArrayType.name.replace('Array', '')} values)`,
		);
	return new ArrayType(buffer);
}

/** `length` values from byte `offset` of a file that holds other blocks too. */
function block(buffer, ArrayType, offset, length, url) {
	const bytes = length * ArrayType.BYTES_PER_ELEMENT;
	if (!(buffer instanceof ArrayBuffer) || buffer.byteLength < offset + bytes)
		throw new Error(
			`${url} has ${buffer?.byteLength ?? 0} bytes, not the ${offset + bytes} its block of ${length} ${ArrayType.name.replace('Array', '')} values from byte ${offset} needs`,
		);
	// A copy: a view would keep the whole file (every attribute) alive for the one asked for.
	return new ArrayType(buffer.slice(offset, offset + bytes));
}

/** pos = position + size · v / 32767 (X3DOM's Int16 decoding; the attribute is v / 32767). */
function dequantisation({ position, size }) {
	const largest = Math.max(...size) || 1;
	// A flat axis keeps a non-zero scale, so that the matrix stays invertible (its values are 0).
	const scale = size.map((s) => (s > 0 ? s : largest));
	return new Matrix4()
		.makeScale(scale[0], scale[1], scale[2])
		.setPosition(position[0], position[1], position[2]);
}

function geometryBytes(geometry) {
	let bytes = 0;
	for (const attribute of Object.values(geometry.attributes)) bytes += attribute.array.byteLength;
	return bytes;
}

function releaseAfterUpload(geometry) {
	for (const attribute of Object.values(geometry.attributes))
		attribute.onUpload(
			/** @this {{ array: import('three').TypedArray | null, releasedByteLength?: number }} */
			function release() {
				this.releasedByteLength = this.array.byteLength;
				this.array = null;
			},
		);
}

function pick(object, keys) {
	const out = {};
	for (const key of keys) if (object[key] !== undefined) out[key] = object[key];
	return out;
}
