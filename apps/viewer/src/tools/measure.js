// Measuring in the scene's units on picked points (GPU picks, so clipped points
// and hidden classes are never measured): distance, height difference, polyline
// length and area. Coordinates stay float64 on the CPU; the drawn line stores
// them relative to its first point, so it does not jitter far from the origin.
import {
	BufferGeometry,
	Float32BufferAttribute,
	Line,
	LineBasicMaterial,
	Points,
	PointsMaterial,
	Vector3,
} from 'three';
import { addToolStyles } from './style.js';

export const MEASURE_MODES = Object.freeze(['off', 'distance', 'height', 'polyline', 'area']);

const _screen = new Vector3();

/** Plain float64 measures of world points (Vector3s); `up` is the scene's unit up vector. */
export const measures = {
	distance: (points) => (points.length >= 2 ? points[0].distanceTo(points[1]) : null),
	height: (points, up) => (points.length >= 2 ? points[1].clone().sub(points[0]).dot(up) : null),
	polyline: (points) => points.slice(1).reduce((sum, p, i) => sum + p.distanceTo(points[i]), 0),
	/** The polygon's area projected on the plane normal to `up` (Newell's formula, relative to the first point). */
	area: (points, up) => {
		if (points.length < 3) return null;
		const o = points[0];
		const normal = new Vector3();
		for (let i = 0; i < points.length; i++) {
			const a = points[i].clone().sub(o);
			const b = points[(i + 1) % points.length].clone().sub(o);
			normal.add(a.cross(b));
		}
		return Math.abs(normal.dot(up)) / 2;
	},
};

export class Measurement {
	/**
	 * @param {import('../scene-view.js').SceneView} view
	 * @param {import('@pointprops/pointprops-material').PointPicker} picker
	 */
	constructor(view, picker) {
		addToolStyles();
		this.view = view;
		this.picker = picker;
		this.mode = 'off';
		this.up = new Vector3(0, 1, 0);
		this.units = '';
		/** @type {Vector3[]} world points, float64 */
		this.points = [];
		this.hits = [];
		this.lineMaterial = new LineBasicMaterial({
			color: 0xffe066,
			depthTest: false,
			transparent: true,
		});
		this.markerMaterial = new PointsMaterial({
			color: 0xffe066,
			size: 7,
			sizeAttenuation: false,
			depthTest: false,
			transparent: true,
		});
		this.line = null;
		this.markers = null;
		this.label = document.createElement('div');
		this.label.className = 'tools-label';
		this.label.hidden = true;
		document.body.append(this.label);
		this.#listen(view.renderer.domElement);
	}

	setMode(mode) {
		this.mode = mode;
		this.clear();
	}

	clear() {
		this.points = [];
		this.hits = [];
		this.#rebuild();
	}

	/** Picks at CSS pixel (x, y) of the canvas and adds the hit; returns it (null: nothing there). */
	addAt(x, y) {
		if (this.mode === 'off') return null;
		const hit = this.picker.pick(this.view.scene, this.view.camera, x, y);
		if (!hit) return null;
		const full = this.mode === 'distance' || this.mode === 'height' ? 2 : Infinity;
		if (this.points.length >= full) this.clear();
		this.points.push(hit.position.clone());
		this.hits.push(hit);
		this.#rebuild();
		return hit;
	}

	/** The current value (scene units; area in square units) or null. */
	get value() {
		if (this.mode === 'off') return null;
		return measures[this.mode](this.points, this.up);
	}

	get text() {
		const value = this.value;
		if (value === null) return '';
		const unit = this.units ? ` ${this.units}` : '';
		const digits = (v) => v.toFixed(3);
		switch (this.mode) {
			case 'distance':
				return `distance ${digits(value)}${unit}`;
			case 'height':
				return `Δh ${value >= 0 ? '+' : ''}${digits(value)}${unit}`;
			case 'polyline':
				return `length ${digits(value)}${unit} (${this.points.length} points)`;
			default:
				return `area ${digits(value)}${unit ? `${unit}²` : ''} (${this.points.length} points)`;
		}
	}

	/** Keeps the label on the last point (called after every render). */
	update() {
		const last = this.points[this.points.length - 1];
		const text = this.text;
		this.label.hidden = !last || !text;
		if (this.label.hidden) return;
		this.label.textContent = text;
		const canvas = this.view.renderer.domElement.getBoundingClientRect();
		_screen.copy(last).project(this.view.camera);
		this.label.style.left = `${canvas.left + ((_screen.x + 1) / 2) * canvas.width}px`;
		this.label.style.top = `${canvas.top + ((1 - _screen.y) / 2) * canvas.height}px`;
	}

	dispose() {
		this.clear();
		this.label.remove();
		this.lineMaterial.dispose();
		this.markerMaterial.dispose();
	}

	#rebuild() {
		for (const object of [this.line, this.markers]) {
			object?.removeFromParent();
			object?.geometry.dispose();
		}
		this.line = this.markers = null;
		if (this.points.length === 0) return this.update();
		const origin = this.points[0];
		const closed = this.mode === 'area' && this.points.length > 2;
		const relative = [...this.points, ...(closed ? [origin] : [])].flatMap((p) =>
			p.clone().sub(origin).toArray(),
		);
		const geometry = () =>
			new BufferGeometry().setAttribute('position', new Float32BufferAttribute(relative, 3));
		this.line = new Line(geometry(), this.lineMaterial);
		this.markers = new Points(geometry(), this.markerMaterial);
		for (const object of [this.line, this.markers]) {
			object.position.copy(origin);
			object.renderOrder = 10;
			object.frustumCulled = false;
			object.userData.measurement = true;
			this.view.scene.add(object);
		}
		this.update();
	}

	// A click (no drag) adds a point; orbiting with the mouse still works.
	#listen(canvas) {
		let down = null;
		canvas.addEventListener('pointerdown', (event) => (down = [event.clientX, event.clientY]));
		canvas.addEventListener('pointerup', (event) => {
			if (!down || this.mode === 'off' || event.button !== 0) return;
			const moved = Math.hypot(event.clientX - down[0], event.clientY - down[1]);
			down = null;
			if (moved > 4) return;
			const rect = canvas.getBoundingClientRect();
			this.addAt(event.clientX - rect.left, event.clientY - rect.top);
		});
	}
}
