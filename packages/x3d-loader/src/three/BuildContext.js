// State of one build: from an X3D scene tree to three.js objects. Handlers (one
// per node type) get the context and ask it for what they need: child objects,
// geometry, textures, files. Everything is cached per X3D node, so a USE shares
// the geometry, material and texture of its DEF and clones only the Object3D.
import { Group, ImageBitmapLoader, Texture, TextureLoader } from 'three';
import { fetchResource } from './fetch.js';
import { limitOf } from './limits.js';
import { drawnWith } from './scene-graph.js';

/** Nodes that are recognised but deliberately not executed or drawn (scripts, sensors, event utilities, followers, shaders, sound). */
export const NOT_EXECUTED =
	/^(Script|.*Sensor|(Boolean|Integer)(Filter|Sequencer|Toggle|Trigger)|TimeTrigger|.*Chaser|.*Damper|ProtoInstance|ComposedShader|PackagedShader|ProgramShader|EspduTransform|Sound|AudioClip|MovieTexture)$/;

export class BuildContext {
	/**
	 * @param {object} options
	 * @param {import('../X3DLoader.js').X3DLoaderBase} options.loader
	 * @param {import('../core/diagnostics.js').Diagnostics} options.diagnostics
	 * @param {import('../core/parse.js').X3DScene} options.scene
	 * @param {string} options.baseURL  where relative URLs of this scene resolve
	 * @param {object} options.shared  state shared with the contexts of Inlines: results and caches
	 */
	constructor({ loader, diagnostics, scene, baseURL, shared }) {
		this.loader = loader;
		this.manager = loader.manager;
		this.options = loader.options;
		this.diagnostics = diagnostics;
		this.scene = scene;
		this.baseURL = baseURL;
		this.shared = shared;
		this.objects = new Map(); // X3DNode → Promise<Object3D | null>
		this.geometries = new Map(); // X3DNode → Promise<GeometryPart[] | null>
		this.textures = new Map(); // X3DNode → Promise<Texture | null>
		this.cache = new Map(); // any per-build memo, keyed by handlers
		/** @type {Map<import('../core/node.js').X3DNode, import('three').Object3D[]>} */
		this.instances = new Map();
		this.unsupported = new Set();
		/** @type {{ url: string, content: string }[] | undefined} the files open above this scene, the root first (set by the loader and Inline) */
		this.inlineChain = undefined;
	}

	handlerOf(node) {
		return this.loader.handlerOf(node.type);
	}

	warn(node, message, where) {
		return this.diagnostics.warn(node, message, where);
	}

	error(node, message, where) {
		return this.diagnostics.error(node, message, where);
	}

	/**
	 * The Object3D of a child node (grouping node, Shape, light, camera…), or null
	 * for nodes that build none. The first request builds it; later ones (USE) get
	 * a clone that shares geometry and materials.
	 */
	async object(node) {
		let pending = this.objects.get(node);
		const first = pending === undefined;
		if (first) {
			// Counted as it starts: siblings start together (Promise.all) before any is built.
			const count = this.shared.objectCount ?? 0;
			if (count >= limitOf(this.options, 'maxObjects')) {
				this.#overLimit(node, 1);
				return null;
			}
			this.shared.objectCount = count + 1;
			pending = this.#buildObject(node);
			this.objects.set(node, pending);
		}
		const built = await pending;
		if (!built) return null;
		if (first) return built;
		const object = this.copyWithinLimit(node, built);
		if (object) {
			if (!this.instances.has(node)) this.instances.set(node, [built]);
			this.instances.get(node).push(object);
		}
		return object;
	}

	/**
	 * A copy of a built object for a USE (or a repeated Inline), sharing geometry
	 * and materials, unless the copies would take the scene past maxObjects: then
	 * null after one warning per node.
	 */
	copyWithinLimit(node, built) {
		const size = subtreeSize(built);
		const max = limitOf(this.options, 'maxObjects');
		const count = this.shared.objectCount ?? 0;
		if (count + size > max) {
			this.#overLimit(node, size);
			return null;
		}
		this.shared.objectCount = count + size;
		return built.clone(true);
	}

	/** One warning per scene (naming the first node left out) once maxObjects is reached. */
	#overLimit(node, size) {
		const shared = this.shared;
		shared.leftOut = (shared.leftOut ?? 0) + 1;
		if (shared.leftOut > 1) {
			shared.overLimitWarning.message = shared.overLimitMessage(shared.leftOut);
			return;
		}
		const max = limitOf(this.options, 'maxObjects');
		shared.overLimitMessage = (count) =>
			`${node.label}${size > 1 ? ` (${size} objects)` : ''} would take the scene past ${max} objects (maxObjects): left out${count > 1 ? `, with ${count - 1} more nodes after it` : ''}`;
		shared.overLimitWarning = this.warn(node, shared.overLimitMessage(1));
	}

	/** The gzip limits of the loader's options, for gunzip. */
	inflateLimits() {
		return {
			maxBytes: limitOf(this.options, 'maxInflatedBytes'),
			maxRatio: limitOf(this.options, 'maxInflateRatio'),
		};
	}

	async #buildObject(node) {
		const handler = this.handlerOf(node);
		if (!handler?.build) return this.#buildUnsupported(node, handler);
		let object;
		try {
			object = await handler.build(node, this);
		} catch (error) {
			if (error?.name === 'X3DLoadError') throw error;
			this.error(node, `could not be built: ${error?.message ?? error}`);
			return null;
		}
		if (!object) return null;
		if (node.def) object.name = node.def;
		object.userData.x3d = {
			type: node.type,
			...(node.def ? { def: node.def } : {}),
			...object.userData.x3d,
		};
		this.instances.set(node, [object]);
		this.#attachMetadata(node, object);
		return object;
	}

	/** Unknown or unsupported nodes: a warning, and their children where they hold any. */
	async #buildUnsupported(node, handler) {
		if (!this.unsupported.has(node)) {
			this.unsupported.add(node);
			let why;
			if (handler) why = `${node.type} is not a child node; ignored here`;
			else if (NOT_EXECUTED.test(node.type))
				why = `${node.type} is not executed or drawn by this loader; ignored`;
			else if (node.known)
				why = `${node.type} is not supported by this loader (its component is not registered); ignored`;
			else
				why = `unknown node ${node.type}${node.nodes('children').length ? '; its children are read' : '; ignored'}`;
			this.warn(node, why);
		}
		const children = node.nodes('children');
		if (children.length === 0 || handler) return null;
		const group = new Group();
		await this.addChildren(group, children);
		group.userData.x3d = { type: node.type, unsupported: true };
		return group;
	}

	#attachMetadata(node, object) {
		const metadata = node.fields.metadata;
		if (metadata && typeof metadata === 'object')
			object.userData.x3d.metadata = metadataValue(metadata);
	}

	/** Builds `nodes` and adds their objects to `parent`, in order. */
	async addChildren(parent, nodes) {
		const objects = await Promise.all(nodes.map((child) => this.object(child)));
		for (const object of objects) if (object) parent.add(object);
		return parent;
	}

	/**
	 * Geometry parts of a geometry node, cached per node (one GPU geometry per DEF'd
	 * geometry) and, for the primitives, per field values: 10⁵ equal Boxes are one
	 * BoxGeometry, not 10⁵ (memory and time of scenes written by generators).
	 * @returns {Promise<GeometryPart[] | null>}
	 */
	geometry(node) {
		let pending = this.geometries.get(node);
		if (!pending) {
			const key = this.#valueKey(node);
			const byValue = key && (this.shared.geometriesByValue ??= new Map());
			pending = (byValue && byValue.get(key)) ?? this.#buildGeometry(node);
			if (byValue) byValue.set(key, pending);
			this.geometries.set(node, pending);
		}
		return pending;
	}

	/** The key of a shareable geometry node's field values, or null (DEF'd nodes and metadata keep their own). */
	#valueKey(node) {
		if (node.def || node.fields.metadata || !this.handlerOf(node)?.sharesGeometryByValue)
			return null;
		const values = [];
		for (const name of node.nodeType.fields.keys()) {
			const value = node.fields[name];
			values.push(
				ArrayBuffer.isView(value) ? Array.from(/** @type {Float32Array} */ (value)) : value,
			);
		}
		return `${node.type} ${JSON.stringify(values)}`;
	}

	async #buildGeometry(node) {
		const handler = this.handlerOf(node);
		if (!handler?.geometry) {
			if (!this.unsupported.has(node)) {
				this.unsupported.add(node);
				this.warn(node, `${node.type} is not a supported geometry; the Shape is left out`);
			}
			return null;
		}
		try {
			const result = await handler.geometry(node, this);
			if (!result) return null;
			const parts = Array.isArray(result) ? result : [result];
			for (const part of parts)
				part.geometry.userData.x3d = { type: node.type, ...(node.def ? { def: node.def } : {}) };
			return parts.length ? parts : null;
		} catch (error) {
			if (error?.name === 'X3DLoadError') throw error;
			this.error(node, `geometry could not be built: ${error?.message ?? error}`);
			return null;
		}
	}

	/** The texture of a texture node (ImageTexture, PixelTexture…), or null after a warning. */
	texture(node) {
		let pending = this.textures.get(node);
		if (!pending) {
			const handler = this.handlerOf(node);
			if (!handler?.texture) {
				this.warn(node, `${node.type} is not a supported texture; ignored`);
				pending = Promise.resolve(null);
			} else {
				pending = Promise.resolve(handler.texture(node, this)).catch((error) => {
					if (error?.name === 'X3DLoadError') throw error;
					this.warn(node, `texture could not be made: ${error?.message ?? error}`);
					return null;
				});
			}
			this.textures.set(node, pending);
		}
		return pending;
	}

	/** Memoises `make()` under `key` for this build. */
	memo(key, make) {
		if (!this.cache.has(key)) this.cache.set(key, make());
		return this.cache.get(key);
	}

	/**
	 * URL of a reference in this scene, resolved once against the scene's file: an
	 * absolute URL (any scheme, or `//host/…`) stays as it is, a root-relative one
	 * (`/a/b.x3d`) keeps its root (joined to the base's origin when the base has one),
	 * and a relative one joins the base, with `.` and `..` resolved. Everything that
	 * fetches (`loadFile`, `loadTexture`, `fetchURL`) takes URLs resolved here.
	 */
	resolveURL(url) {
		return resolveAgainst(url, this.baseURL);
	}

	/**
	 * @overload
	 * @param {string[]} urls
	 * @param {import('../core/node.js').X3DNode} node
	 * @param {{ responseType?: 'arraybuffer' | 'text', field?: string, quiet?: boolean, detailed?: false }} [options]
	 * @returns {Promise<{ data: ArrayBuffer | string, url: string } | null>}
	 */
	/**
	 * @overload
	 * @param {string[]} urls
	 * @param {import('../core/node.js').X3DNode} node
	 * @param {{ responseType?: 'arraybuffer' | 'text', field?: string, quiet?: boolean, detailed: true }} options
	 * @returns {Promise<{ data: ArrayBuffer | string, url: string } | { data: null, failure: string }>}
	 */
	/**
	 * Fetches the first URL of `urls` that loads, through the LoadingManager: null after a
	 * warning (none when `quiet`) when none loads; with `detailed`, `{ data: null, failure }`.
	 * @param {string[]} urls
	 * @param {import('../core/node.js').X3DNode} node
	 * @param {{ responseType?: 'arraybuffer' | 'text', field?: string, quiet?: boolean, detailed?: boolean }} [options]
	 */
	async loadFile(
		urls,
		node,
		{ responseType = 'arraybuffer', field = 'url', quiet = false, detailed = false } = {},
	) {
		const failures = [];
		for (const url of urls) {
			const resolved = this.resolveURL(url);
			try {
				const data = await this.fetchURL(resolved, responseType);
				return { data, url: resolved };
			} catch (error) {
				failures.push(`${url}: ${error?.message ?? error}`);
			}
		}
		if (!quiet)
			this.warn(node, urls.length ? `could not load ${failures.join('; ')}` : 'no URL given', {
				field,
			});
		return detailed
			? { data: null, failure: failures.map((f) => f.replace(/^[^:]*: /, '')).join('; ') }
			: null;
	}

	/**
	 * Fetches one URL already resolved by `resolveURL`, through the LoadingManager.
	 * @param {string} url
	 * @param {'arraybuffer' | 'text'} [responseType]
	 * @param {{ byApp?: boolean }} [options]
	 */
	fetchURL(url, responseType = 'arraybuffer', { byApp = false } = {}) {
		return fetchResource(this.manager, url, {
			responseType,
			requestHeader: this.loader.requestHeader,
			withCredentials: this.loader.withCredentials,
			timeout: limitOf(this.options, 'fetchTimeout'),
			maxBytes: limitOf(this.options, 'maxFileBytes'),
			// URLs the app gave (its options), not the scene, are not held to the scene's policy.
			policy: byApp ? undefined : this.shared.policy,
		});
	}

	/**
	 * Loads an image texture from the first URL that works (colour space sRGB).
	 * @returns {Promise<Texture | null>} null after a warning
	 */
	async loadTexture(urls, node) {
		const imageLoader = this.#imageLoader();
		if (!imageLoader) {
			this.warn(
				node,
				'images cannot be decoded here (no DOM or createImageBitmap); texture left out',
				{ field: 'url' },
			);
			return null;
		}
		const failures = [];
		for (const url of urls) {
			const resolved = this.resolveURL(url);
			try {
				const refused = this.shared.policy?.(resolved);
				if (refused) throw new Error(`not fetched: ${refused}`);
				const loaded = await imageLoader.loadAsync(resolved);
				const texture = loaded instanceof Texture ? loaded : new Texture(loaded);
				this.checkTexturePixels(texture);
				if (!(loaded instanceof Texture)) texture.flipY = false; // ImageBitmaps arrive flipped by the loader
				texture.userData.url = resolved;
				return texture;
			} catch (error) {
				failures.push(`${url}${error?.message ? `: ${error.message}` : ''}`);
			}
		}
		this.warn(
			node,
			urls.length
				? `texture not loaded (${failures.join('; ')}); drawn without it`
				: 'no URL given; drawn without a texture',
			{
				field: 'url',
			},
		);
		return null;
	}

	/** Throws when a texture's image has more pixels than maxTexturePixels (its memory is given back). */
	checkTexturePixels(texture) {
		const image = texture.image;
		const pixels = (image?.width ?? 0) * (image?.height ?? 0);
		const max = limitOf(this.options, 'maxTexturePixels');
		if (pixels > max) {
			texture.dispose();
			image.close?.();
			throw new Error(
				`${image.width}×${image.height} pixels is more than ${max} (maxTexturePixels)`,
			);
		}
	}

	#imageLoader() {
		if (this.loader.textureLoader) return this.loader.textureLoader;
		if (typeof document !== 'undefined') {
			return new TextureLoader(this.manager)
				.setCrossOrigin(this.loader.crossOrigin)
				.setWithCredentials(this.loader.withCredentials);
		}
		if (typeof createImageBitmap !== 'undefined') {
			const loader = new ImageBitmapLoader(this.manager);
			loader.setOptions({ imageOrientation: 'flipY' });
			loader.setCrossOrigin(this.loader.crossOrigin);
			return loader;
		}
		return null;
	}

	/** The Object3Ds built for a node: the first and the clones made for its USEs. */
	instancesOf(node) {
		return this.instances.get(node) ?? [];
	}

	/** The drawn objects made with an appearance node, by material (for its animation targets). */
	drawnWith(node, field) {
		return drawnWith(this, node, field);
	}
}

const SCHEME = /^[a-z][a-z0-9+.-]*:/i;

/** `url` resolved against `base` (see BuildContext.resolveURL); exported for the loader's tests. */
export function resolveAgainst(url, base = '') {
	if (SCHEME.test(url) || url.startsWith('//')) return url;
	if (SCHEME.test(base)) {
		try {
			return new URL(url, base).href;
		} catch {
			// not a URL the platform can parse: joined as a path below
		}
	}
	if (url.startsWith('/')) return normalizePath(url);
	return normalizePath(base + url);
}

const subtreeSizes = new WeakMap();

/** Objects in a built subtree (built subtrees do not change, so counted once). */
function subtreeSize(object) {
	let size = subtreeSizes.get(object);
	if (size === undefined) {
		size = 0;
		object.traverse(() => size++);
		subtreeSizes.set(object, size);
	}
	return size;
}

/** Removes `.` and `x/..` segments of a relative or rooted path. */
function normalizePath(path) {
	const [head, query = ''] = path.split(/(?=[?#])/);
	const out = [];
	for (const segment of head.split('/')) {
		if (segment === '.') continue;
		if (
			segment === '..' &&
			out.length &&
			out[out.length - 1] !== '..' &&
			out[out.length - 1] !== ''
		)
			out.pop();
		else out.push(segment);
	}
	return out.join('/') + query;
}

function metadataValue(node) {
	if (!node || typeof node !== 'object' || !node.fields) return undefined;
	const value =
		node.type === 'MetadataSet'
			? node.nodes('value').map(metadataValue)
			: Array.from(node.fields.value ?? []);
	return { type: node.type, name: node.fields.name, reference: node.fields.reference, value };
}

/** @typedef {import('../../types/index.js').GeometryPart} GeometryPart  declared once, in types/index.d.ts */
