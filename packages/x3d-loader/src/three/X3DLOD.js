// X3D's LOD (19775-1, 23.4.3) as a three.js LOD: the renderer calls update(camera)
// before each frame (autoUpdate), which picks the level from the viewer's distance
// to `center`, measured in the LOD's local coordinates (the camera's position
// taken into them, scaling included), as the standard says. X_ITE measures in view
// coordinates; the two agree unless a Transform above the LOD scales.
//
// Level i is shown while range[i−1] ≤ d < range[i] (level 0 below range[0], the last
// level from the last range on); with fewer children than ranges + 1 the last child
// serves the farther ranges, with more the extra ones are never shown. With an
// empty range the loader shows level 0, the most detailed (X3D leaves the choice to
// the browser; X_ITE picks by frame rate). forceTransitions TRUE steps one level
// per frame towards the chosen one, as X_ITE does, so every level is shown on the
// way; FALSE switches at once (X3D lets a browser skip levels then).
import { LOD, Matrix4, Vector3 } from 'three';

const _eye = /*@__PURE__*/ new Vector3();
const _toLocal = /*@__PURE__*/ new Matrix4();

export class X3DLOD extends LOD {
	constructor() {
		super();
		this.isX3DLOD = true;
		this.type = 'X3DLOD';
		/** X3D's center, in local coordinates. */
		this.center = new Vector3();
		/** X3D's range: increasing distances, in local units. */
		this.ranges = [];
		this.forceTransitions = false;
		/** The level shown (X3D's level_changed), −1 before the first one. */
		this.level = -1;
	}

	/** Adds X3D's children as levels: child i from range[i − 1] on (see the module comment). */
	setLevels(children, ranges) {
		this.ranges = Array.from(ranges);
		children.forEach((child, i) =>
			this.addLevel(child, i === 0 ? 0 : (this.ranges[i - 1] ?? Infinity)),
		);
		this.showLevel(this.levels.length ? 0 : -1);
		return this;
	}

	/** The level X3D shows at distance `d` (local units) from the center. */
	levelForDistance(d) {
		if (this.levels.length === 0) return -1;
		let level = 0;
		while (level < this.ranges.length && d >= this.ranges[level]) level++;
		return Math.min(level, this.levels.length - 1);
	}

	/** The viewer's distance to the center in local coordinates (matrixWorld must be current). */
	distanceTo(camera) {
		_eye.setFromMatrixPosition(camera.matrixWorld);
		_eye.applyMatrix4(_toLocal.copy(this.matrixWorld).invert());
		return _eye.distanceTo(this.center);
	}

	/** Called by the renderer before each frame (autoUpdate). */
	update(camera) {
		if (this.levels.length === 0) return;
		let level = this.levelForDistance(this.distanceTo(camera));
		if (this.forceTransitions && this.level >= 0 && level !== this.level)
			level = this.level + Math.sign(level - this.level);
		this.showLevel(level);
	}

	/** Shows level `level` alone. */
	showLevel(level) {
		this.levels.forEach((entry, i) => (entry.object.visible = i === level));
		this.level = level;
		this._currentLevel = Math.max(level, 0);
	}

	copy(source, recursive) {
		super.copy(source, recursive);
		this.center.copy(source.center);
		this.ranges = [...source.ranges];
		this.forceTransitions = source.forceTransitions;
		this.showLevel(source.level);
		return this;
	}
}
