// Clipping shared by points and meshes: boxes and planes become one list of
// three.js Planes (world space, float64), given to every material of a scene as
// `clippingPlanes`. Meshes clip per fragment with three's own code; points with
// PointPropertiesMaterial test the same planes once per point (shaders/clipping.glsl.js),
// so a point is kept or dropped whole; picking renders with the same materials,
// so clipped points are never picked.
//
// mode 'inside' keeps what lies inside every box and on the positive side of every
// plane (three's default: a plane clips its negative side); 'outside' removes
// exactly that region and keeps the rest (the planes negated, with three's
// clipIntersection: clipped where on the negative side of all). Several boxes
// intersect: the union of boxes is not expressible with three's planes.
import { Matrix4, Plane, Vector3 } from 'three';

export const CLIP_MODES = Object.freeze(['inside', 'outside']);

const _point = /*@__PURE__*/ new Vector3();
const _normal = /*@__PURE__*/ new Vector3();

/** The six inward planes of `box` (local) placed by `matrix` (world), in float64. */
export function boxPlanes(box, matrix = new Matrix4()) {
	const planes = [];
	for (let axis = 0; axis < 3; axis++) {
		for (const [side, sign] of [
			[box.min, 1],
			[box.max, -1],
		]) {
			_normal.set(0, 0, 0).setComponent(axis, sign);
			_point.set(0, 0, 0).setComponent(axis, side.getComponent(axis));
			planes.push(new Plane().setFromNormalAndCoplanarPoint(_normal, _point).applyMatrix4(matrix));
		}
	}
	return planes;
}

export class PointCloudClipping {
	/** @param {{ mode?: 'inside' | 'outside' }} [options] */
	constructor({ mode = 'inside' } = {}) {
		/** The planes every clipped material shares (three reads them each frame). */
		this.planes = [];
		/** The region's planes, normals inward (what 'inside' keeps). */
		this.regionPlanes = [];
		this.boxes = [];
		this.userPlanes = [];
		this._mode = 'inside';
		this._materials = new Set();
		this.mode = mode;
	}

	get mode() {
		return this._mode;
	}
	set mode(value) {
		if (!CLIP_MODES.includes(value))
			throw new TypeError(
				`PointCloudClipping: mode must be 'inside' or 'outside', got ${JSON.stringify(value)}`,
			);
		this._mode = value;
		for (const material of this._materials) material.clipIntersection = value === 'outside';
		this._rebuild();
	}

	/** Adds a box: a Box3 in the frame `matrix` places in the world (rotation, georeferenced offset). */
	addBox(box, matrix = new Matrix4()) {
		this.boxes.push({ box: box.clone(), matrix: matrix.clone() });
		this._rebuild();
		return this;
	}

	/** Adds a plane (world space; its positive side is kept in 'inside' mode). */
	addPlane(plane) {
		this.userPlanes.push(plane.clone());
		this._rebuild();
		return this;
	}

	clear() {
		this.boxes.length = 0;
		this.userPlanes.length = 0;
		this._rebuild();
		return this;
	}

	/** Whether a world point (float64) survives the clipping, as the shaders decide. */
	keeps(point) {
		if (this.regionPlanes.length === 0) return true;
		const inside = this.regionPlanes.every((plane) => plane.distanceToPoint(point) >= 0);
		return this._mode === 'inside' ? inside : !inside;
	}

	/**
	 * Clips every material under `root` (meshes, lines, points). Pass the renderer
	 * to switch on three's local clipping, which material clipping planes need.
	 */
	apply(root, renderer) {
		if (renderer) renderer.localClippingEnabled = true;
		root.traverse((object) => {
			for (const material of [object.material ?? []].flat()) {
				material.clippingPlanes = this.planes;
				material.clipIntersection = this._mode === 'outside';
				this._materials.add(material);
			}
		});
		return this;
	}

	/** Undoes apply() for every material it touched. */
	remove() {
		for (const material of this._materials) {
			material.clippingPlanes = null;
			material.clipIntersection = false;
		}
		this._materials.clear();
	}

	_rebuild() {
		this.regionPlanes = [
			...this.boxes.flatMap(({ box, matrix }) => boxPlanes(box, matrix)),
			...this.userPlanes,
		];
		// In place: the materials hold this array; three compares its length each frame.
		this.planes.length = 0;
		for (const plane of this.regionPlanes)
			this.planes.push(this._mode === 'outside' ? plane.clone().negate() : plane);
	}
}
