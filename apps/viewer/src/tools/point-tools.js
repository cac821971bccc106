// The viewer's point-cloud tools: attribute colours (with the legend), clipping
// box, eye-dome lighting and measuring, as lil-gui folders acting on every
// PointPropertiesMaterial of the scene. One ClassificationPalette is shared by
// all of them, so a class hidden in the legend disappears everywhere.
import { Box3, Matrix4, Vector3 } from 'three';
import {
	ClassificationPalette,
	EyeDomeLighting,
	GRADIENT_NAMES,
	PointCloudClipping,
	PointPicker,
} from '@pointprops/pointprops-material';
import { Legend } from './legend.js';
import { MEASURE_MODES, Measurement } from './measure.js';

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
// Attributes every geometry may have that are not survey fields.
const NOT_SCALARS = new Set(['position', 'normal', 'color', 'uv', 'uv1', 'uv2', 'uv3', 'tangent']);
const _box = new Box3();

export class PointTools {
	/** @param {import('../scene-view.js').SceneView} view */
	constructor(view) {
		this.view = view;
		this.palette = new ClassificationPalette();
		this.edl = new EyeDomeLighting(view.renderer, { strength: 1, radius: 1.4 });
		this.edl.enabled = false;
		this.picker = new PointPicker(view.renderer, { radius: 4 });
		this.measurement = new Measurement(view, this.picker);
		this.legend = new Legend();
		this.clipping = new PointCloudClipping();
		this.materials = [];
		this.params = {};
	}

	/** Draws through EDL when it is on (SceneView.render calls this). */
	render(scene, camera) {
		this.edl.render(scene, camera);
		this.measurement.update();
	}

	/** New scene: shares the palette, finds the attributes and ranges, rebuilds the folders. */
	showScene(gui, materials) {
		const view = this.view;
		this.materials = materials;
		for (const material of materials) material.classificationPalette = this.palette;
		this.measurement.clear();
		this.clipping.remove();
		this.clipping.clear();
		const scalars = new Set();
		const points = [];
		view.scene.traverse((object) => {
			if (!object.isPoints || !object.material?.isPointPropertiesMaterial) return;
			points.push(object);
			for (const name of Object.keys(object.geometry.attributes))
				if (!NOT_SCALARS.has(name)) scalars.add(name);
		});
		this.points = points;
		this.scalars = [...scalars];
		const first = materials[0];
		const bounds = pointBounds(points);
		this.bounds = bounds;
		this.params = {
			colorBy: first?.colorBy ?? 'color',
			attribute: this.scalars.find((n) => n !== 'classification') ?? '',
			gradient: typeof first?.gradient === 'string' ? first.gradient : 'viridis',
			weight: first?.attributeColorWeight ?? 1,
			axis: 'y',
			elevationMin: 0,
			elevationMax: 1,
			intensityMin: 0,
			intensityMax: 65535,
			intensityGamma: 1,
			attributeMin: 0,
			attributeMax: 1,
			clip: false,
			clipMode: 'inside',
			clipMin: [0, 0, 0],
			clipMax: [1, 1, 1],
			edl: this.edl.enabled,
			edlStrength: this.edl.strength,
			edlRadius: this.edl.radius,
			measure: 'off',
			clearMeasure: () => this.measurement.clear(),
		};
		this.#fitElevation();
		this.#fitScalar('intensity', 'intensityMin', 'intensityMax');
		if (this.params.attribute)
			this.#fitScalar(this.params.attribute, 'attributeMin', 'attributeMax');
		// X3D's UNIT statement names the length unit; without one, X3D's metres.
		const units = view.result?.scene.userData.x3d?.units ?? [];
		this.measurement.units =
			units.find((unit) => unit.category?.toLowerCase() === 'length')?.name ?? 'm';
		return [
			this.#colourFolder(gui),
			this.#clippingFolder(gui),
			this.#edlFolder(gui),
			this.#measureFolder(gui),
		];
	}

	/** Applies the colour parameters to every material and updates the legend. */
	applyColours() {
		const p = this.params;
		const has = (name) => this.scalars.includes(name);
		for (const material of this.materials) {
			material.colorBy =
				(p.colorBy === 'classification' && !has('classification')) ||
				(p.colorBy === 'intensity' && !has('intensity')) ||
				(p.colorBy === 'attribute' && !p.attribute)
					? 'color'
					: p.colorBy;
			if (p.attribute) material.colorAttribute = p.attribute;
			material.gradient = p.gradient;
			material.attributeColorWeight = p.weight;
			material.elevationAxis = AXES[p.axis];
			material.elevationRange = [p.elevationMin, p.elevationMax];
			material.intensityRange = [p.intensityMin, p.intensityMax];
			material.intensityGamma = p.intensityGamma;
			material.attributeRange = [p.attributeMin, p.attributeMax];
		}
		this.measurement.up.fromArray(AXES[p.axis]);
		this.#updateLegend();
	}

	applyClipping() {
		const p = this.params;
		this.clipping.remove();
		this.clipping.clear();
		if (!p.clip || !this.bounds) return;
		const { min, max } = this.bounds;
		const at = (fractions) =>
			new Vector3(
				...fractions.map(
					(f, k) => min.getComponent(k) + f * (max.getComponent(k) - min.getComponent(k)),
				),
			);
		this.clipping.mode = p.clipMode;
		this.clipping.addBox(new Box3(at(p.clipMin), at(p.clipMax)), new Matrix4());
		this.clipping.apply(this.view.scene, this.view.renderer);
	}

	#updateLegend() {
		const p = this.params;
		const mode = this.materials[0]?.colorBy ?? 'color';
		if (mode === 'classification' || (mode === 'color' && this.scalars.includes('classification')))
			this.legend.showClasses(this.palette, this.#classesInScene(), () => {});
		else if (mode === 'elevation')
			this.legend.showGradient(`elevation (${p.axis})`, p.gradient, [
				p.elevationMin,
				p.elevationMax,
			]);
		else if (mode === 'intensity')
			this.legend.showGradient('intensity', 'grayscale', [p.intensityMin, p.intensityMax], 0);
		else if (mode === 'attribute')
			this.legend.showGradient(p.attribute, p.gradient, [p.attributeMin, p.attributeMax]);
		else this.legend.clear();
	}

	// Classes present where CPU arrays exist, else the ASPRS standard ones.
	#classesInScene() {
		const present = new Set();
		let known = false;
		for (const object of this.points) {
			const attribute = object.geometry.attributes.classification;
			if (!attribute?.array) continue;
			known = true;
			for (let i = 0; i < attribute.count; i++) present.add(attribute.getX(i));
		}
		return known ? [...present].sort((a, b) => a - b) : [...Array(19).keys()];
	}

	#fitElevation() {
		const k = 'xyz'.indexOf(this.params.axis);
		if (!this.bounds) return;
		this.params.elevationMin = this.bounds.min.getComponent(k);
		this.params.elevationMax = this.bounds.max.getComponent(k);
	}

	#fitScalar(name, minKey, maxKey) {
		let min = Infinity;
		let max = -Infinity;
		for (const object of this.points) {
			const attribute = object.geometry.attributes[name];
			if (!attribute?.array) continue;
			for (let i = 0; i < attribute.count; i++) {
				const v = attribute.getX(i);
				if (v < min) min = v;
				if (v > max) max = v;
			}
		}
		if (min <= max) Object.assign(this.params, { [minKey]: min, [maxKey]: max });
	}

	#colourFolder(gui) {
		const p = this.params;
		const apply = () => this.applyColours();
		const folder = gui.addFolder('Point colours');
		const modes = ['color', 'elevation'];
		if (this.scalars.includes('classification')) modes.push('classification');
		if (this.scalars.includes('intensity')) modes.push('intensity');
		if (this.scalars.length) modes.push('attribute');
		folder.add(p, 'colorBy', modes).name('colour by').onChange(apply);
		folder.add(p, 'gradient', GRADIENT_NAMES).onChange(apply);
		folder.add(p, 'weight', 0, 1).name('blend with RGB').onChange(apply);
		const range = (key, min, max) => folder.add(p, key, min, max).onChange(apply);
		const low = this.bounds ? Math.min(...this.bounds.min.toArray()) : 0;
		const high = this.bounds ? Math.max(...this.bounds.max.toArray()) : 1;
		const margin = (high - low) * 0.5 || 1;
		folder
			.add(p, 'axis', Object.keys(AXES))
			.name('elevation axis')
			.onChange(() => {
				this.#fitElevation();
				folder.controllersRecursive().forEach((c) => c.updateDisplay());
				apply();
			});
		range('elevationMin', low - margin, high + margin).name('elevation min');
		range('elevationMax', low - margin, high + margin).name('elevation max');
		if (this.scalars.includes('intensity')) {
			range('intensityMin', 0, 65535).name('intensity min');
			range('intensityMax', 0, 65535).name('intensity max');
			range('intensityGamma', 0.1, 4).name('intensity gamma');
		}
		if (this.scalars.length) {
			folder.add(p, 'attribute', this.scalars).onChange((name) => {
				this.#fitScalar(name, 'attributeMin', 'attributeMax');
				folder.controllersRecursive().forEach((c) => c.updateDisplay());
				apply();
			});
			folder.add(p, 'attributeMin').name('attribute min').onChange(apply);
			folder.add(p, 'attributeMax').name('attribute max').onChange(apply);
		}
		if (this.materials.length === 0) for (const c of folder.controllers) c.disable();
		this.applyColours();
		return folder.close();
	}

	#clippingFolder(gui) {
		const p = this.params;
		const apply = () => this.applyClipping();
		const folder = gui.addFolder('Clipping box').close();
		folder.add(p, 'clip').name('clip').onChange(apply);
		folder.add(p, 'clipMode', ['inside', 'outside']).name('keep').onChange(apply);
		['x', 'y', 'z'].forEach((axis, k) => {
			folder.add(p.clipMin, String(k), 0, 1).name(`${axis} from`).onChange(apply);
			folder.add(p.clipMax, String(k), 0, 1).name(`${axis} to`).onChange(apply);
		});
		return folder;
	}

	#edlFolder(gui) {
		const p = this.params;
		const folder = gui.addFolder('Eye-dome lighting').close();
		folder
			.add(p, 'edl')
			.name('EDL on')
			.onChange((on) => (this.edl.enabled = on));
		folder
			.add(p, 'edlStrength', 0, 5)
			.name('strength')
			.onChange((v) => (this.edl.strength = v));
		folder
			.add(p, 'edlRadius', 0.5, 4)
			.name('radius (px)')
			.onChange((v) => (this.edl.radius = v));
		return folder;
	}

	#measureFolder(gui) {
		const p = this.params;
		const folder = gui.addFolder('Measure').close();
		folder
			.add(p, 'measure', MEASURE_MODES)
			.name('click to measure')
			.onChange((mode) => this.measurement.setMode(mode));
		folder.add(p, 'clearMeasure').name('clear');
		return folder;
	}
}

/** The world box of the point clouds (float64), or null. */
function pointBounds(points) {
	const box = new Box3();
	for (const object of points) box.union(_box.setFromObject(object));
	return box.isEmpty() ? null : box;
}
