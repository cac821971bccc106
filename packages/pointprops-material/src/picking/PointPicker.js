// GPU picking: the scene is drawn once more, into a small float target around
// the cursor (the camera's view offset narrows the frustum, so three.js culls
// every object not under the cursor), with each point material's own shaders
// switched to writing ids (shaders/picking.glsl.js) and meshes writing theirs.
// The depth test makes the nearest surface win, point or mesh. The winning
// point's values then come from the geometry in float64: its CPU arrays when
// they exist, else one more tiny draw that reads the vertex back from the GPU
// (VertexReader), so picking works on BinaryGeometry whose arrays were released.
import {
	Matrix4,
	NearestFilter,
	NoBlending,
	RGBAFormat,
	FloatType,
	ShaderMaterial,
	Vector2,
	Vector3,
	Vector4,
	WebGLRenderTarget,
	Color,
} from 'three';
import { definesKey } from '../features.js';
import { VertexReader } from './VertexReader.js';

const meshVertexShader = /* glsl */ `
#include <common>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
varying float vViewDepth;
void main() {
	#include <begin_vertex>
	#include <project_vertex>
	vViewDepth = - mvPosition.z;
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
}
`;

const meshFragmentShader = /* glsl */ `
uniform float pickObjectId;
varying float vViewDepth;
#include <common>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	gl_FragColor = vec4( pickObjectId, - 1.0, - 1.0, vViewDepth );
}
`;

const _size = /*@__PURE__*/ new Vector2();
const _clearColor = /*@__PURE__*/ new Color();
const _ray = /*@__PURE__*/ new Vector4();
const _inverse = /*@__PURE__*/ new Matrix4();

/**
 * @typedef {object} PickResult
 * @property {'point' | 'mesh'} kind
 * @property {import('three').Object3D} object
 * @property {number} index  the point's vertex index (points), -1 for meshes
 * @property {Vector3} position  world coordinates, float64
 * @property {Record<string, number | number[]>} attributes  the point's other attributes (getX semantics: normalized ones in [0, 1] or [-1, 1], others as stored)
 * @property {number} depth  eye-space depth of the hit (float32)
 * @property {[number, number]} pixel  CSS pixel of the hit
 * @property {'cpu' | 'gpu'} source  where the point's values were read
 */

export class PointPicker {
	/**
	 * @param {import('three').WebGLRenderer} renderer
	 * @param {{ radius?: number }} [options] radius: CSS pixels around the cursor searched (the nearest hit to the cursor wins)
	 */
	constructor(renderer, { radius = 4 } = {}) {
		this.renderer = renderer;
		this.radius = radius;
		this._target = new WebGLRenderTarget(1, 1, {
			type: FloatType,
			format: RGBAFormat,
			minFilter: NearestFilter,
			magFilter: NearestFilter,
			depthBuffer: true,
			generateMipmaps: false,
		});
		this._pointMaterials = new WeakMap();
		this._meshMaterials = new WeakMap();
		this._reader = new VertexReader(renderer);
		this._pixels = new Float32Array(4);
	}

	/**
	 * Picks what is drawn at CSS pixel (x, y) of the canvas (origin top-left), or
	 * near it: the hit nearest the cursor within `radius`. Synchronous: the answer
	 * waits for the GPU once (one small draw of what lies under the cursor).
	 * @returns {PickResult | null}
	 */
	pick(scene, camera, x, y) {
		const renderer = this.renderer;
		const ratio = renderer.getPixelRatio();
		renderer.getDrawingBufferSize(_size);
		const radius = Math.max(0, Math.round(this.radius * ratio));
		const span = 2 * radius + 1;
		const cx = x * ratio;
		const cy = y * ratio;
		const left = Math.floor(cx) - radius;
		const top = Math.floor(cy) - radius;

		const pickCamera = camera.clone(false);
		pickCamera.matrixWorldAutoUpdate = false;
		pickCamera.matrixWorld.copy(camera.matrixWorld);
		pickCamera.matrixWorldInverse.copy(camera.matrixWorldInverse);
		pickCamera.setViewOffset(_size.x, _size.y, left, top, span, span);

		const objects = this._render(scene, pickCamera, span);
		const pixels = this._read(span);
		const best = nearestHit(pixels, span, cx - left, cy - top);
		if (!best) return null;
		const [id, high, low, depth] = pixels.subarray(best.offset, best.offset + 4);
		const object = objects[Math.round(id) - 1];
		/** @type {[number, number]} */
		const pixel = [(left + best.column + 0.5) / ratio, (top + best.row + 0.5) / ratio];
		if (high < 0) {
			const position = unprojectDepth(camera, pixel, _size, ratio, depth);
			return {
				kind: 'mesh',
				object,
				index: -1,
				position,
				attributes: {},
				depth,
				pixel,
				source: 'gpu',
			};
		}
		const index = Math.round(high) * 65536 + Math.round(low);
		const values = this._reader.read(object.geometry, index);
		const position = values.position.applyMatrix4(object.matrixWorld);
		return {
			kind: 'point',
			object,
			index,
			position,
			attributes: values.attributes,
			depth,
			pixel,
			source: values.source,
		};
	}

	dispose() {
		this._target.dispose();
		this._reader.dispose();
	}

	// Draws the ids; returns the objects by id − 1. Everything is put back afterwards.
	_render(scene, camera, span) {
		const renderer = this.renderer;
		const objects = [];
		const restore = [];
		scene.traverseVisible((object) => {
			if (!object.material) return;
			const materials = [object.material].flat();
			let picked = null;
			if (object.isPoints && materials.every((m) => m.isPointPropertiesMaterial))
				picked = materials.map((m) => this._pointMaterial(m));
			else if (object.isMesh && !object.isSkinnedMesh)
				picked = materials.map((m) => this._meshMaterial(m));
			if (picked) {
				objects.push(object);
				object.userData.__pickId = objects.length;
				restore.push([object, 'material', object.material]);
				object.material = Array.isArray(object.material) ? picked : picked[0];
			} else {
				restore.push([object, 'visible', true]);
				object.visible = false;
			}
		});
		const background = scene.background;
		const target = renderer.getRenderTarget();
		const autoClear = renderer.autoClear;
		const clearAlpha = renderer.getClearAlpha();
		renderer.getClearColor(_clearColor);
		const xr = renderer.xr.enabled;
		try {
			scene.background = null;
			renderer.xr.enabled = false;
			this._target.setSize(span, span);
			renderer.setRenderTarget(this._target);
			renderer.setClearColor(0x000000, 0);
			renderer.autoClear = true;
			renderer.render(scene, camera);
		} finally {
			scene.background = background;
			renderer.xr.enabled = xr;
			renderer.setRenderTarget(target);
			renderer.setClearColor(_clearColor, clearAlpha);
			renderer.autoClear = autoClear;
			for (const [object, key, value] of restore) object[key] = value;
		}
		return objects;
	}

	_read(span) {
		if (this._pixels.length !== span * span * 4) this._pixels = new Float32Array(span * span * 4);
		this.renderer.readRenderTargetPixels(this._target, 0, 0, span, span, this._pixels);
		return this._pixels;
	}

	// The source material's shaders and uniforms (shared, so every value stays live) with POINT_PICKING.
	_pointMaterial(source) {
		let pick = this._pointMaterials.get(source);
		if (!pick) {
			pick = new ShaderMaterial({
				vertexShader: source.vertexShader,
				fragmentShader: source.fragmentShader,
				uniforms: { ...source.uniforms, pickObjectId: { value: 0 } },
			});
			pick.isPointPickingMaterial = true;
			pick.onBeforeRender = (renderer, scene, camera, geometry, object) => {
				source.onBeforeRender(renderer, scene, camera, geometry, object);
				syncPointMaterial(pick, source);
				pick.uniforms.pickObjectId.value = object.userData.__pickId;
				pick.uniformsNeedUpdate = true;
			};
			this._pointMaterials.set(source, pick);
		}
		syncPointMaterial(pick, source);
		return pick;
	}

	_meshMaterial(source) {
		let pick = this._meshMaterials.get(source);
		if (!pick) {
			pick = new ShaderMaterial({
				vertexShader: meshVertexShader,
				fragmentShader: meshFragmentShader,
				uniforms: { pickObjectId: { value: 0 } },
				clipping: true,
				blending: NoBlending,
			});
			pick.onBeforeRender = (renderer, scene, camera, geometry, object) => {
				pick.uniforms.pickObjectId.value = object.userData.__pickId;
				pick.uniformsNeedUpdate = true;
			};
			this._meshMaterials.set(source, pick);
		}
		pick.side = source.side;
		pick.clippingPlanes = source.clippingPlanes;
		pick.clipIntersection = source.clipIntersection;
		pick.depthTest = source.depthTest;
		pick.depthWrite = true;
		return pick;
	}
}

/** Keeps a point picking material compiling what its source compiles (plus the id output). */
function syncPointMaterial(pick, source) {
	const key = definesKey(source.defines);
	if (pick.userData.definesKey !== key || pick.lights !== source.lights) {
		pick.defines = { ...source.defines, POINT_PICKING: '' };
		pick.lights = source.lights;
		pick.userData.definesKey = key;
		pick.needsUpdate = true;
	}
	// Material properties (not defines) that three turns into defines: USE_COLOR, …
	if (pick.vertexColors !== source.vertexColors) {
		pick.vertexColors = source.vertexColors;
		pick.needsUpdate = true;
	}
	pick.fog = source.fog;
	pick.clippingPlanes = source.clippingPlanes;
	pick.clipIntersection = source.clipIntersection;
	pick.alphaTest = source.alphaTest;
	pick.depthTest = source.depthTest;
	pick.depthWrite = true;
	pick.blending = NoBlending;
	pick.transparent = false;
}

/**
 * The hit pixel nearest the cursor (window coordinates, y down), nearer depth on
 * ties; but where that is a mesh, a point in the window lying in front of it
 * wins (points are small: the pixel under the cursor is often the surface they
 * lie on, and a point the search radius reaches is what the user aims at). Points
 * behind the mesh are hidden in the id buffer or lie deeper, so a nearer mesh stays the hit.
 */
function nearestHit(pixels, span, cursorX, cursorY) {
	let best = null;
	let bestPoint = null;
	for (let row = 0; row < span; row++) {
		for (let column = 0; column < span; column++) {
			// readPixels rows run bottom-up.
			const offset = ((span - 1 - row) * span + column) * 4;
			if (!(pixels[offset] > 0)) continue;
			const d2 = (column + 0.5 - cursorX) ** 2 + (row + 0.5 - cursorY) ** 2;
			const depth = pixels[offset + 3];
			const hit = { offset, row, column, d2, depth };
			const closer = (other) => !other || d2 < other.d2 || (d2 === other.d2 && depth < other.depth);
			if (closer(best)) best = hit;
			if (pixels[offset + 1] >= 0 && closer(bestPoint)) bestPoint = hit;
		}
	}
	if (
		best &&
		pixels[best.offset + 1] < 0 &&
		bestPoint &&
		bestPoint.depth <= best.depth * (1 + 1e-3)
	)
		return bestPoint;
	return best;
}

/** The world point (float64) at CSS pixel `pixel` whose eye-space depth is `depth`. */
function unprojectDepth(camera, pixel, size, ratio, depth) {
	const ndcX = ((pixel[0] * ratio) / size.x) * 2 - 1;
	const ndcY = 1 - ((pixel[1] * ratio) / size.y) * 2;
	_inverse.copy(camera.projectionMatrixInverse);
	// A point on the pixel's ray, in eye space; the ray meets z = −depth.
	_ray.set(ndcX, ndcY, 0.5, 1).applyMatrix4(_inverse);
	const eye = new Vector3(_ray.x / _ray.w, _ray.y / _ray.w, _ray.z / _ray.w);
	if (camera.isOrthographicCamera) eye.z = -depth;
	else eye.multiplyScalar(-depth / eye.z);
	return eye.applyMatrix4(camera.matrixWorld);
}
