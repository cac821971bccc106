// The browser half of the bench: loads a condition's X3D scene with X3DLoader,
// drives its camera animation with an AnimationMixer at fixed times, and times
// frames as docs/design.md §5 says: render, then a 1×1 readPixels (the only call that
// waits for the frame), with EXT_disjoint_timer_query_webgl2 alongside.
import {
	AnimationMixer,
	Points,
	PointsMaterial,
	Scene,
	SRGBColorSpace,
	TextureLoader,
} from 'three';
import { applyViewpointAspect, playX3DAnimations, X3DLoader } from '@pointprops/x3d-loader';
import { PointPropertiesMaterial } from '@pointprops/pointprops-material';
import { expose, getRenderer, toBase64 } from '../../../../test/harness/page.js';
import { createImageError } from '../image-error.js';
import { createFrameTimer } from './frame-timer.js';
import {
	cameraRig,
	directionalLights,
	fetchBinary,
	float32Points,
	quantizedPoints,
} from './objects.js';

const state = {
	renderer: null,
	gl: null,
	frames: null, // createFrameTimer(gl)
	width: 0,
	height: 0,
	attenuation: null,
	view: null, // { scene, camera, mixer, materials, light }
	references: new Map(),
	baseline: null,
};

function setup({ width, height, attenuation = [1, 0, 0.01] }) {
	state.attenuation = attenuation;
	state.renderer = getRenderer({ width, height });
	state.renderer.setClearColor(0x000000, 1);
	state.gl = state.renderer.getContext();
	state.frames = createFrameTimer(state.gl);
	state.width = width;
	state.height = height;
}

function environment() {
	const gl = state.gl;
	const debug = gl.getExtension('WEBGL_debug_renderer_info');
	const range = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE);
	return {
		userAgent: navigator.userAgent,
		hardwareConcurrency: navigator.hardwareConcurrency,
		renderer: gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER),
		vendor: gl.getParameter(debug ? debug.UNMASKED_VENDOR_WEBGL : gl.VENDOR),
		version: gl.getParameter(gl.VERSION),
		shadingLanguage: gl.getParameter(gl.SHADING_LANGUAGE_VERSION),
		aliasedPointSizeRange: [range[0], range[1]],
		maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE),
		timerQuery: Boolean(state.frames.timer),
		drawingBuffer: [gl.drawingBufferWidth, gl.drawingBufferHeight],
		devicePixelRatio: window.devicePixelRatio,
	};
}

// ---------------------------------------------------------------- the sweep

/**
 * Loads one condition's scene with X3DLoader and checks that it built what the
 * bench measures: the BinaryGeometry points with a PointPropertiesMaterial, the
 * texture, the Viewpoint and its animation along Listing 3.3's path, the light.
 * Anything missing is an error: the bench measures the project's loader.
 */
async function loadScene({ url, count, path, texture }) {
	disposeView();
	const warnings = [];
	const loader = new X3DLoader().setOptions({
		pointLighting: 'sphere',
		onWarning: (w) => warnings.push(w.message ?? String(w)),
	});
	const result = await loader.loadAsync(url);
	const scene = result.scene;
	const missing = (what) => new Error(`bench: X3DLoader did not build ${what} of ${url}`);

	const points = [];
	let light = null;
	scene.traverse((object) => {
		if (object.isPoints) points.push(object);
		if (object.isDirectionalLight) light ??= object;
	});
	const drawn = points.reduce((sum, p) => sum + (p.geometry.attributes.position?.count ?? 0), 0);
	if (drawn !== count || !points.every((p) => p.material.isPointPropertiesMaterial)) {
		throw missing(`${count} points with a PointPropertiesMaterial (it drew ${drawn})`);
	}
	const materials = [...new Set(points.map((p) => p.material))];
	if (texture && !materials.every((m) => m.map)) throw missing('the ImageTexture');
	if (!light) throw missing('the DirectionalLight');

	const camera = result.cameras[0];
	if (!camera) throw missing('the Viewpoint');
	applyViewpointAspect(camera, state.width / state.height);
	const mixer = new AnimationMixer(scene);
	playX3DAnimations(mixer, result);
	if (!followsPath(mixer, camera, path, scene)) throw missing("Listing 3.3's camera animation");

	state.view = { scene, camera, mixer, materials, light };
	return { warnings };
}

/** Does the camera sit where Listing 3.3 puts it halfway along the path? */
function followsPath(mixer, camera, path, scene) {
	mixer.setTime(path.cycleInterval / 2);
	scene.updateMatrixWorld(true);
	const at = camera.getWorldPosition(camera.position.clone());
	const expected = path.position.map((p, k) => p + path.travel[k] / 2);
	const length = Math.hypot(...path.travel);
	return Math.hypot(at.x - expected[0], at.y - expected[1], at.z - expected[2]) < 1e-3 * length;
}

/** Scale and light change on the loaded material, as the thesis's sliders did. */
function applyCondition({ scale, light }) {
	for (const material of state.view.materials) {
		material.pointSizeScaleFactor = scale;
		material.pointSizeMinValue = 1;
		material.pointSizeMaxValue = scale;
		material.attenuation = state.attenuation;
		material.shape = 'round'; // every condition, as the thesis
		material.lighting = light ? 'sphere' : 'unlit';
	}
	state.view.light.visible = Boolean(light);
}

function renderAt(view, time) {
	view.mixer.setTime(time);
	state.renderer.render(view.scene, view.camera);
}

/** Frames at `times`, the first dropped (frame-timer.js). */
const timeFrames = (view, times) => state.frames.timeFrames((time) => renderAt(view, time), times);

async function measure({ scale, light, times }) {
	applyCondition({ scale, light });
	return timeFrames(state.view, times);
}

/** Frames turned top row first, for PNGs. */
function topDown(data) {
	const { drawingBufferWidth: width, drawingBufferHeight: height } = state.gl;
	const row = width * 4;
	const flipped = new Uint8Array(data.length);
	for (let y = 0; y < height; y++) {
		flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
	}
	return { width, height, data: toBase64(flipped) };
}

/**
 * Frames at `times` against the reference frames stored under `referenceKey`
 * (stored now when `reference` is true). Returns the error and, when asked, the
 * middle frame.
 */
function compareFrames(view, { times, referenceKey, reference, keepImage }) {
	const error = createImageError();
	let image = null;
	times.forEach((time, i) => {
		renderAt(view, time);
		const frame = state.frames.readFrame();
		const key = `${referenceKey}|${i}`;
		if (reference) state.references.set(key, frame);
		const expected = state.references.get(key);
		if (!expected) throw new Error(`bench: no reference frame ${key}`);
		error.add(frame, expected);
		if (keepImage && i === Math.floor(times.length / 2)) image = topDown(frame);
	});
	return { ...error.result(), image };
}

function imageError({ scale, light, ...options }) {
	applyCondition({ scale, light });
	return compareFrames(state.view, options);
}

function disposeView() {
	const view = state.view;
	if (!view) return;
	view.scene.traverse((object) => {
		object.geometry?.dispose();
		const materials = Array.isArray(object.material) ? object.material : [object.material];
		for (const material of materials) {
			if (!material) continue;
			material.map?.dispose();
			material.dispose();
		}
	});
	state.renderer.renderLists.dispose();
	state.view = null;
}

// ---------------------------------------------------------------- baselines

/** The baselines' scene: both geometries of the same points, the same camera path, 0–4 lights. */
async function prepareBaselines({ coord, color, box, path, texture, maxLights }) {
	disposeView();
	const codes = await fetchBinary(coord, Int16Array);
	const colors = await fetchBinary(color, Uint8Array);
	const scene = new Scene();
	const rig = cameraRig(path, state.width / state.height);
	scene.add(rig.rig);
	const mixer = new AnimationMixer(scene);
	mixer.clipAction(rig.clip).play();
	const lights = directionalLights(path.lightDirection, maxLights);
	for (const light of lights) scene.add(light);
	const map = await new TextureLoader().loadAsync(texture);
	map.colorSpace = SRGBColorSpace;
	const object = new Points();
	object.matrixAutoUpdate = false;
	scene.add(object);
	state.baseline = {
		view: { scene, camera: rig.camera, mixer },
		object,
		lights,
		map,
		parts: {
			int16: quantizedPoints(codes, colors, box),
			float32: float32Points(codes, colors, box),
		},
		materials: new Map(),
	};
}

/**
 * Puts a variant on the baseline object: { geometry: 'float32' | 'int16',
 * material: 'three' | 'pointprops', shape, texture, lighting, lights } at a
 * constant size in px (PointProperties with min = max = scale, attenuation 1 0 0).
 */
function useVariant(variant, size) {
	const baseline = state.baseline;
	const part = baseline.parts[variant.geometry];
	baseline.object.geometry = part.geometry;
	baseline.object.matrix.copy(part.matrix);
	baseline.object.matrixWorldNeedsUpdate = true;
	const key = `${variant.name}|${part.colorSpace}`;
	let material = baseline.materials.get(key);
	if (!material) {
		material =
			variant.material === 'three'
				? new PointsMaterial({ vertexColors: true, sizeAttenuation: false })
				: new PointPropertiesMaterial({
						vertexColors: true,
						vertexColorSpace: part.colorSpace,
						shape: variant.shape ?? 'square',
						lighting: variant.lighting ?? 'unlit',
						map: variant.texture ? baseline.map : null,
						attenuation: [1, 0, 0],
					});
		baseline.materials.set(key, material);
	}
	if (material.isPointsMaterial) material.size = size;
	else {
		material.pointSizeScaleFactor = size;
		material.pointSizeMinValue = size;
		material.pointSizeMaxValue = size;
	}
	baseline.object.material = material;
	baseline.lights.forEach((light, i) => (light.visible = i < (variant.lights ?? 0)));
}

async function measureVariant({ variant, size, times }) {
	useVariant(variant, size);
	return timeFrames(state.baseline.view, times);
}

function variantError({ variant, size, ...options }) {
	useVariant(variant, size);
	return compareFrames(state.baseline.view, options);
}

// ---------------------------------------------------------------- budget sweep

const budget = { view: null, full: null, cloud: null, result: null, references: [] };
/** Both drawings' PointProperties: 1 px points (the sweep's attenuation does not matter at min = max). */
const FULL_POINT_PROPERTIES = {
	material: { pointSizeScaleFactor: 1, pointSizeMinValue: 1, pointSizeMaxValue: 1 },
	attenuation: [1, 0, 0.01],
};
const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/**
 * The budget sweep's two drawings of the same points along the camera path: the
 * full draw (one BinaryGeometry's worth of normalized Int16 + Uint8 buffers, as
 * the loader uploads them) and the octree, loaded with X3DLoader and streaming.
 * The first frame's time runs from the load's start to the root drawn.
 */
async function budgetSetup({
	coord,
	color,
	octree,
	box,
	path,
	width,
	height,
	densityScale,
	densityGrowth,
	minNodePixels,
}) {
	disposeView();
	const renderer = getRenderer({ width, height });
	renderer.setClearColor(0x000000, 1);
	const root = new Scene();
	const rig = cameraRig(path, width / height);
	root.add(rig.rig);
	const mixer = new AnimationMixer(root);
	mixer.clipAction(rig.clip).play();
	budget.view = { root, camera: rig.camera, mixer };

	const started = performance.now();
	const result = await new X3DLoader()
		.setOptions({ densitySize: true, pointMemoryBudget: 1024 * 2 ** 20 })
		.loadAsync(octree);
	const cloud = result.pointClouds[0];
	if (!cloud) throw new Error(`bench: X3DLoader streamed no point cloud from ${octree}`);
	cloud.minNodePixels = minNodePixels;
	// The full draw's PointProperties (x3d-pack writes its own Appearance).
	Object.assign(cloud.material, FULL_POINT_PROPERTIES.material);
	cloud.material.attenuation = FULL_POINT_PROPERTIES.attenuation;
	cloud.material.densitySizeScale = densityScale;
	if (densityGrowth !== null && densityGrowth !== undefined)
		cloud.material.densityGrowthScale = densityGrowth;
	budgetTime(0);
	cloud.update(rig.camera, renderer);
	renderer.render(result.scene, rig.camera);
	state.frames.waitForFrame();
	const firstFrameMs = performance.now() - started;
	budget.cloud = cloud;
	budget.result = result;

	const codes = await fetchBinary(coord, Int16Array);
	const colors = await fetchBinary(color, Uint8Array);
	const part = quantizedPoints(codes, colors, box);
	const material = PointPropertiesMaterial.fromX3D(
		{ ...FULL_POINT_PROPERTIES.material, attenuation: FULL_POINT_PROPERTIES.attenuation },
		null,
		null,
		{ vertexColors: true, vertexColorSpace: 'srgb' },
	);
	const points = new Points(part.geometry, material);
	points.matrixAutoUpdate = false;
	points.matrix.copy(part.matrix);
	const scene = new Scene();
	scene.add(points);
	// The noise floor: the same points in another (seeded) order, drawn the same way.
	const order = shuffledPoints(codes, colors);
	const shuffled = new Points(
		quantizedPoints(order.codes, order.colors, box).geometry,
		material.clone(),
	);
	shuffled.matrixAutoUpdate = false;
	shuffled.matrix.copy(part.matrix);
	const shuffledScene = new Scene();
	shuffledScene.add(shuffled);
	budget.full = { scene, points, shuffledScene, shuffled };
	return {
		firstFrameMs,
		total: cloud.stats.total,
		material: cloud.material.type,
		densityGrowth: cloud.material.densityGrowthScale,
	};
}

function budgetTime(time) {
	budget.view.mixer.setTime(time);
	budget.view.root.updateMatrixWorld(true);
}

/** Streams until the cloud has what this view wants (no frames drawn meanwhile), then one untimed frame uploads it. */
async function settle() {
	const { cloud } = budget;
	const camera = budget.view.camera;
	for (let i = 0; i < 5000; i++) {
		cloud.update(camera, state.renderer);
		if (!cloud.loading) break;
		await pause(2);
	}
	cloud.update(camera, state.renderer);
	state.renderer.render(budget.result.scene, camera);
	state.frames.waitForFrame();
}

function timedFrames(draw, repeats) {
	const wall = [];
	for (let r = 0; r < repeats; r++) {
		const start = performance.now();
		draw();
		state.frames.waitForFrame();
		wall.push(performance.now() - start);
	}
	return wall;
}

/** Points in a seeded random order (Fisher–Yates on the indices). */
function shuffledPoints(codes, colors) {
	const n = codes.length / 3;
	const order = Uint32Array.from({ length: n }, (_, i) => i);
	let seed = 12345;
	for (let i = n - 1; i > 0; i--) {
		seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
		const j = Math.floor((seed / 4294967296) * (i + 1));
		const swap = order[i];
		order[i] = order[j];
		order[j] = swap;
	}
	const outCodes = new Int16Array(codes.length);
	const outColors = new Uint8Array(colors.length);
	for (let i = 0; i < n; i++)
		for (let k = 0; k < 3; k++) {
			outCodes[i * 3 + k] = codes[order[i] * 3 + k];
			outColors[i * 3 + k] = colors[order[i] * 3 + k];
		}
	return { codes: outCodes, colors: outColors };
}

/**
 * The full draw at every time: frame times, and the reference frames; and the
 * noise floor, the same points in another order against those references.
 */
async function budgetFull({ times, repeats, keepImage }) {
	const { scene, shuffledScene } = budget.full;
	const camera = budget.view.camera;
	budget.references = [];
	const wall = [];
	const noise = createImageError(2, { width: state.gl.drawingBufferWidth });
	const draw = () => state.renderer.render(scene, camera);
	let image = null;
	times.forEach((time, i) => {
		budgetTime(time);
		if (i === 0) draw(); // uploads 9 bytes a point, compiles the shader
		wall.push(...timedFrames(draw, repeats));
		draw();
		const reference = state.frames.readFrame();
		budget.references.push(reference);
		if (keepImage && i === Math.floor(times.length / 2)) image = topDown(reference);
		state.renderer.render(shuffledScene, camera);
		noise.add(state.frames.readFrame(), reference);
	});
	return {
		wall,
		shown: budget.full.points.geometry.attributes.position.count,
		noise: noise.result(),
		image,
	};
}

/** One budget × density size: frame times (update + render + readPixels), error against the full draw. */
async function budgetMeasure({ budget: pointBudget, densitySize, times, repeats, keepImage }) {
	const { cloud } = budget;
	const camera = budget.view.camera;
	cloud.pointBudget = pointBudget;
	cloud.densitySize = densitySize;
	cloud.maxUploadsPerFrame = Infinity;
	const gl = state.gl;
	const error = createImageError(2, { width: gl.drawingBufferWidth });
	const wall = [];
	const shown = [];
	const gpuBytes = [];
	const draw = () => {
		cloud.update(camera, state.renderer);
		state.renderer.render(budget.result.scene, camera);
	};
	let image = null;
	for (const [i, time] of times.entries()) {
		budgetTime(time);
		await settle();
		wall.push(...timedFrames(draw, repeats));
		shown.push(cloud.stats.shown);
		gpuBytes.push(cloud.stats.gpuBytes);
		draw();
		const frame = state.frames.readFrame();
		error.add(frame, budget.references[i]);
		if (keepImage && i === Math.floor(times.length / 2)) image = topDown(frame);
	}
	return { wall, shown, gpuBytes, error: error.result(), image };
}

/**
 * The oracle subsample: the first `count` of the shuffled points (a uniform random
 * subset, no octree) at a constant `size` px, against the full draw.
 */
function budgetRandom({ counts, sizes, times }) {
	const { shuffledScene, shuffled } = budget.full;
	const camera = budget.view.camera;
	const rows = [];
	for (const count of counts)
		for (const size of sizes) {
			shuffled.geometry.setDrawRange(0, count);
			Object.assign(shuffled.material, {
				pointSizeScaleFactor: size,
				pointSizeMinValue: size,
				pointSizeMaxValue: size,
			});
			const error = createImageError(2, { width: state.gl.drawingBufferWidth });
			times.forEach((time, i) => {
				budgetTime(time);
				state.renderer.render(shuffledScene, camera);
				error.add(state.frames.readFrame(), budget.references[i]);
			});
			rows.push({ count, size, ...error.result() });
		}
	shuffled.geometry.dispose(); // not needed again
	return rows;
}

function budgetDispose() {
	budget.cloud?.dispose();
	budget.full?.points.geometry.dispose();
	budget.full?.points.material.dispose();
	Object.assign(budget, { view: null, full: null, cloud: null, result: null, references: [] });
	state.renderer.renderLists.dispose();
}

expose({
	budgetSetup,
	budgetFull,
	budgetMeasure,
	budgetRandom,
	budgetDispose,
	setup,
	environment,
	loadScene,
	measure,
	imageError,
	prepareBaselines,
	measureVariant,
	variantError,
	dispose: () => {
		disposeView();
		state.references.clear();
	},
});
