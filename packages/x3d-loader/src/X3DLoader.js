// X3DLoader: X3D scenes (XML .x3d, and X3D in HTML pages as X3DOM writes them)
// to three.js objects, in three.js's loader conventions.
import { DirectionalLight, Group, Loader, LoaderUtils, Scene } from 'three';
import { Diagnostics, X3DLoadError } from './core/diagnostics.js';
import { parseX3D } from './core/parse.js';
import { NodeRegistry } from './core/registry.js';
import { BuildContext, resolveAgainst } from './three/BuildContext.js';
import { contentKey } from './three/content-key.js';
import { fetchResource } from './three/fetch.js';
import { gunzip, isGzip } from './three/handlers/X3DOM/binary/inflate.js';
import { DEFAULT_LIMITS, limitOf } from './three/limits.js';
import { computeStats } from './three/stats.js';
import { carryEnvironment } from './three/environment.js';
import { COLOR_MODELS } from './three/shading/color-model.js';
import { originPolicy } from './three/origins.js';
import { moveChildren } from './three/scene-graph.js';

/**
 * The loader without node handlers: register the components a scene needs
 * (`register(...grouping, ...shape, ...)`), or use `X3DLoader` from the
 * package's main entry, which registers all of them.
 *
 * ```js
 * const loader = new X3DLoaderBase().register(...groupingHandlers, ...shapeHandlers, ...pointHandlers);
 * const { scene, cameras, warnings } = await loader.loadAsync('cloud.x3d');
 * ```
 */
export class X3DLoaderBase extends Loader {
	/** @param {import('three').LoadingManager} [manager] */
	constructor(manager) {
		super(manager);
		/** @type {Map<string, NodeHandler>} */
		this.handlers = new Map();
		/** @type {import('../types/index.js').X3DLoaderOptions} */
		this.options = {
			strict: false,
			allScenes: false,
			/**
			 * 'x3d' (default): as X3D browsers draw (X_ITE's LINEAR_WHEN_PHYSICAL_MATERIAL):
			 * Material, UnlitMaterial, lines and points mixed and lit in sRGB, PhysicalMaterial in
			 * linear; 'linear': three.js's linear workflow for all. See three/shading/color-model.js.
			 */
			colorModel: 'x3d',
			/** Lighting of points without PointProperties' own choice: 'unlit' (X3D), 'sphere' or 'normals'. */
			pointLighting: undefined,
			/** Keep CPU copies of binary buffers after upload (for raycasting). */
			keepBinaryData: false,
			/** BinaryGeometry bounds: 'declared' (position ± size/2, no pass over the data) or 'data' (exact). */
			binaryBounds: 'declared',
			/** x3d-pack point octrees: 'stream' (under a point budget) or 'static' (the plain X3D scene graph). */
			pointOctrees: 'stream',
			/** Streaming clouds: points drawn per frame at most. */
			pointBudget: 1_000_000,
			/** Streaming clouds: GPU bytes of point buffers kept at most (least recently drawn evicted). */
			pointMemoryBudget: 256 * 1024 * 1024,
			/** Splat sizes that follow the density of the drawn level (streaming clouds). */
			densitySize: false,
			/** Streaming tuning: minNodePixels, maxRequests, maxBytesInFlight, maxUploadsPerFrame, attributes. */
			streaming: {},
			/**
			 * Text's fonts by X3D family name (SERIF, SANS, TYPEWRITER or any name a FontStyle
			 * lists): a three.js Font, typeface data or a typeface JSON URL, or an object of
			 * them by style (PLAIN, BOLD, ITALIC, BOLDITALIC). Replaces the bundled faces of a
			 * generic family. See three/text/fonts.js.
			 */
			fonts: undefined,
			/** x3d-pack's extra BinaryGeometry attributes (x3d-pack:attributes): 'all', 'none' or a list of names. */
			binaryAttributes: 'all',
			onWarning: undefined,
			/**
			 * Where resources may be fetched from: a list of origins ('https://example.org'),
			 * or a function (url: URL) => boolean. Default: in browsers every http(s) origin
			 * (CORS guards them); elsewhere (Node) only the root scene's origin.
			 */
			allowedOrigins: undefined,
			...DEFAULT_LIMITS,
		};
		/** The shared state of loads under way (abort() disposes their streaming clouds). */
		this.pending = new Set();
		this.textureLoader = null;
	}

	/**
	 * Adds handlers for node types; a handler replaces an earlier one of the same node name.
	 * @param {...(NodeHandler | NodeHandler[])} handlers
	 */
	register(...handlers) {
		for (const handler of handlers.flat()) {
			if (!handler?.type?.name)
				throw new Error(
					'THREE.X3DLoader: register() needs handlers of the form { type: NodeType, build?, geometry?, texture?, material?, targets? }',
				);
			this.handlers.set(handler.type.name.toLowerCase(), handler);
		}
		this.registry = null;
		return this;
	}

	/** Removes the handler of a node type. */
	unregister(typeName) {
		this.handlers.delete(typeName.toLowerCase());
		this.registry = null;
		return this;
	}

	handlerOf(typeName) {
		return this.handlers.get(typeName.toLowerCase());
	}

	/** Options: strict (warnings become errors), allScenes (every <x3d> of a page), colorModel, pointLighting, keepBinaryData, binaryBounds, fonts (Text), onWarning. */
	setOptions(options) {
		if (options.colorModel !== undefined && !COLOR_MODELS.includes(options.colorModel))
			throw new TypeError(
				`THREE.X3DLoader: colorModel must be one of ${COLOR_MODELS.map((m) => `'${m}'`).join(', ')}, got ${JSON.stringify(options.colorModel)}`,
			);
		if (options.fonts != null && typeof options.fonts !== 'object')
			throw new TypeError(
				'THREE.X3DLoader: fonts must be an object of fonts by family name, e.g. { SANS: font }',
			);
		Object.assign(this.options, options);
		return this;
	}

	/** A loader for images (TextureLoader by default in browsers; ImageBitmapLoader in workers). */
	setTextureLoader(textureLoader) {
		this.textureLoader = textureLoader;
		return this;
	}

	/**
	 * @param {string} url
	 * @param {(result: X3DResult) => void} onLoad
	 * @param {(event: ProgressEvent) => void} [onProgress]
	 * @param {(error: unknown) => void} [onError]
	 */
	load(url, onLoad, onProgress, onError) {
		// The scene's URL, resolved once (against setPath's path); its folder is the base
		// for the scene's own references unless setResourcePath gave one.
		const sceneURL = resolveAgainst(url, this.path);
		const base = this.resourcePath || LoaderUtils.extractUrlBase(sceneURL);
		// An extra item keeps manager.onLoad from firing before the scene's own resources are in.
		this.manager.itemStart(url);
		const fail = (caught) => {
			const error = asLoadError(caught, LoaderUtils.resolveURL(url, this.path));
			if (onError) onError(error);
			else console.error(error);
			this.manager.itemError(url);
			this.manager.itemEnd(url);
		};
		fetchResource(this.manager, sceneURL, {
			requestHeader: this.requestHeader,
			withCredentials: this.withCredentials,
			onProgress,
			timeout: limitOf(this.options, 'fetchTimeout'),
			maxBytes: limitOf(this.options, 'maxFileBytes'),
		})
			.then((data) => this.parse(data, base, sceneURL))
			.then((result) => {
				onLoad(result);
				this.manager.itemEnd(url);
			})
			.catch(fail);
	}

	/**
	 * Parses X3D text (or its bytes, UTF-8, optionally gzipped) and builds the scene.
	 * External resources (Inline, textures, binary buffers) load asynchronously.
	 *
	 * @param {string | ArrayBuffer | Uint8Array} data
	 * @param {string} [path]  base URL for relative references
	 * @param {string} [url]  the file's URL, named in warnings
	 * @returns {Promise<X3DResult>}
	 */
	async parse(data, path = '', url = '') {
		const shared = createShared();
		this.pending.add(shared);
		try {
			const text = await decodeText(data, url || path || '', this.options);
			const diagnostics = new Diagnostics({
				strict: this.options.strict,
				onWarning: this.options.onWarning,
			});
			shared.policy = originPolicy(this.options.allowedOrigins, url || path || '');
			return await this.#build(text, path, url, diagnostics, shared);
		} catch (error) {
			throw asLoadError(error, url || path || '');
		} finally {
			this.pending.delete(shared);
		}
	}

	/**
	 * Stops loads under way: their streaming clouds stop fetching and free their
	 * GPU buffers, and their promises reject with an AbortError. Clouds of loads
	 * that have finished are the app's (see StreamingPointCloud.dispose).
	 */
	abort() {
		for (const shared of this.pending) {
			shared.aborted = true;
			for (const cloud of shared.pointClouds) cloud.dispose();
		}
		return this;
	}

	async #build(text, path, url, diagnostics, shared) {
		const document = this.parseDocument(text, url || path || '', diagnostics);
		const scene = new Scene();
		scene.name = document.meta.title ?? '';
		const roots = [];
		for (const x3dScene of document.scenes) {
			const context = new BuildContext({
				loader: this,
				diagnostics,
				scene: x3dScene,
				baseURL: path,
				shared,
			});
			// The root scene heads the chain of open files that Inline cycles are found in.
			context.inlineChain = [{ url: url || path, content: contentKey(text) }];
			roots.push(await this.buildScene(context));
		}
		if (roots.length === 1) {
			moveChildren(roots[0], scene);
		} else {
			for (const root of roots) scene.add(root);
		}
		scene.userData.x3d = {
			type: 'Scene',
			version: document.version,
			profile: document.profile,
			meta: document.meta,
			components: document.components,
			units: document.units,
		};
		const navigationInfo = shared.navigationInfos[0] ?? null;
		const headlightOn = navigationInfo ? navigationInfo.headlight : true;
		// The first Background and Fog are the bound ones.
		const background = shared.backgrounds[0] ?? null;
		if (background && !(background.transparency >= 1))
			scene.background = background.texture ?? background.color;
		const fog = shared.fogs[0]?.fog ?? null;
		if (fog) scene.fog = fog;
		if (shared.aborted) {
			for (const cloud of shared.pointClouds) cloud.dispose();
			const error = new Error('THREE.X3DLoader: load aborted');
			error.name = 'AbortError';
			throw error;
		}
		return {
			scene,
			cameras: shared.cameras,
			animations: shared.animations,
			lights: shared.lights,
			background,
			fog,
			navigationInfo,
			warnings: diagnostics.list,
			metadata: {
				...document.meta,
				worldInfo: shared.worldInfo,
				version: document.version,
				profile: document.profile,
			},
			stats: computeStats(scene),
			/** x3d-pack point octrees streaming under a point budget: call update(camera, renderer) per frame. */
			pointClouds: shared.pointClouds,
			/** Adds X3D's headlight (NavigationInfo headlight, on by default) to a camera; returns it, or null when off. */
			attachHeadlight: (camera) => (headlightOn ? attachHeadlight(camera) : null),
			/** Sets the bound Background and Fog on the Scene given to renderer.render() (done on scene.add when it has none). */
			applyEnvironment: carryEnvironment(scene),
		};
	}

	/** Text to the X3D node tree (the three.js-free core), with this loader's node types. */
	parseDocument(text, url, diagnostics) {
		if (!this.registry)
			this.registry = new NodeRegistry([...this.handlers.values()].map((handler) => handler.type));
		return parseX3D(text, {
			url,
			registry: this.registry,
			diagnostics,
			allScenes: this.options.allScenes,
			maxDepth: limitOf(this.options, 'maxDepth'),
			maxElements: limitOf(this.options, 'maxElements'),
		});
	}

	/** Builds one X3D scene into a Group, then runs the handlers' scene-wide passes (ROUTEs → animations). */
	async buildScene(context) {
		const root = new Group();
		root.userData.x3d = { type: 'Scene' };
		await context.addChildren(root, context.scene.root.nodes('children'));
		for (const handler of new Set(this.handlers.values())) {
			if (handler.afterBuild) await handler.afterBuild(context);
		}
		if (context.scene.routes.length && !context.routesHandled) {
			context.warn(
				null,
				`${context.scene.routes.length} ROUTE(s) ignored: no animation handlers are registered`,
				{ url: context.scene.url },
			);
		}
		return root;
	}
}

function createShared() {
	return {
		cameras: [],
		lights: [],
		animations: [],
		backgrounds: [],
		navigationInfos: [],
		fogs: [],
		worldInfo: null,
		inlines: new Map(),
		pointClouds: [],
	};
}

function attachHeadlight(camera) {
	// X3D: a directional light of intensity 1 along the view direction. In three.js's
	// units a Lambert surface under a light of intensity π looks as X3D's intensity 1.
	const light = new DirectionalLight(0xffffff, Math.PI);
	light.name = 'X3D headlight';
	light.position.set(0, 0, 0);
	light.target.position.set(0, 0, -1);
	camera.add(light);
	camera.add(light.target);
	return light;
}

async function decodeText(data, url, options) {
	if (typeof data === 'string') return data;
	let bytes = data instanceof Uint8Array ? data : new Uint8Array(data);
	if (isGzip(bytes)) {
		try {
			bytes = new Uint8Array(
				await gunzip(bytes, {
					maxBytes: limitOf(options, 'maxInflatedBytes'),
					maxRatio: limitOf(options, 'maxInflateRatio'),
				}),
			);
		} catch (error) {
			throw new X3DLoadError({
				severity: 'error',
				url,
				message: `gzipped scene: ${error.message}`,
			});
		}
	}
	try {
		return new TextDecoder('utf-8').decode(bytes);
	} catch (error) {
		// V8 strings end at 2²⁹ − 24 characters (512 MiB).
		throw new X3DLoadError({
			severity: 'error',
			url,
			message: `${bytes.byteLength} bytes do not fit in one string (${error.message})`,
		});
	}
}

/**
 * Every failure of a load as an X3DLoadError naming the file (and line and
 * column where it has them): a failed fetch, a stack overflow, a bug.
 */
function asLoadError(error, url) {
	// An abort is the app's own doing, not a failure of the scene.
	if (error?.name === 'X3DLoadError' || error?.name === 'AbortError') return error;
	const wrapped = new X3DLoadError({
		severity: 'error',
		url,
		message:
			error?.name === 'RangeError'
				? `${error.message} (the scene is too large or too deep)`
				: String(error?.message ?? error),
	});
	wrapped.cause = error;
	return wrapped;
}

/** @typedef {import('../types/index.js').NodeHandler} NodeHandler  declared once, in types/index.d.ts */

/** @typedef {import('../types/index.js').X3DResult} X3DResult  declared once, in types/index.d.ts */
