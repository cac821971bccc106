// Streams point octrees the test packed with X3DLoader and renders frames
// the way an app does (cloud.update, then render), recording per frame what the
// renderer drew (renderer.info), what the cloud says, and the nodes' events.
import * as THREE from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { PointPropertiesMaterial } from '@pointprops/pointprops-material';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

const state = { result: null, cloud: null, camera: null, renderer: null, events: [], requests: [] };

// Every request the page makes, so that a test can see that a disposed cloud fetches no more.
const pageFetch = window.fetch.bind(window);
window.fetch = (input, init) => {
	state.requests.push(String(input?.url ?? input));
	return pageFetch(input, init);
};

function makeCamera(
	{ position, target, fov = 45, near = 0.1, far = 5000, up = [0, 1, 0] },
	aspect,
) {
	const camera = new THREE.PerspectiveCamera(fov, aspect, near, far);
	camera.up.fromArray(up);
	camera.position.fromArray(position);
	camera.lookAt(new THREE.Vector3().fromArray(target));
	camera.updateMatrixWorld(true);
	return camera;
}

const pause = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

function frame() {
	const { cloud, camera, renderer, result } = state;
	const stats = cloud.update(camera, renderer);
	renderer.render(result.scene, camera);
	return {
		rendered: renderer.info.render.points,
		calls: renderer.info.render.calls,
		geometries: renderer.info.memory.geometries,
		drawn: cloud.drawn.map(({ node, count }) => ({ name: node.name, count, of: node.count })),
		...stats,
	};
}

expose({
	/** Loads `url`; `material` sets properties of the cloud's material (e.g. PointProperties' sizes). */
	async open({ url, options = {}, camera, material = {}, width = 128, height = 128 }) {
		state.cloud?.dispose();
		state.events = [];
		const requestsBefore = state.requests.length;
		state.renderer = getRenderer({ width, height });
		state.renderer.setClearColor(0x000000, 1);
		const started = performance.now();
		state.result = await new X3DLoader().setOptions(options).loadAsync(url);
		const loadMs = performance.now() - started;
		state.cloud = state.result.pointClouds[0] ?? null;
		state.camera = makeCamera(camera, width / height);
		if (!state.cloud) return { clouds: 0, warnings: state.result.warnings.map(String) };
		Object.assign(state.cloud.material, material);
		for (const type of ['nodeload', 'nodeevict', 'nodeerror'])
			state.cloud.addEventListener(type, ({ node }) =>
				state.events.push({ type, name: node.name, depth: node.depth }),
			);
		// What the load fetched: all the first frame draws (its update starts fetching more).
		const requests = state.requests.slice(requestsBefore);
		const first = frame();
		return {
			clouds: state.result.pointClouds.length,
			requests,
			loadMs,
			first,
			material: state.cloud.material.type,
			warnings: state.result.warnings.map(String),
		};
	},

	/** Frames until the cloud has nothing more to load (or `max`), one per task; optionally moving the camera. */
	async frames({ max = 1500, camera, until = 'idle' } = {}) {
		if (camera) state.camera = makeCamera(camera, state.camera.aspect);
		const frames = [];
		for (let i = 0; i < max; i++) {
			frames.push(frame());
			if (until === 'idle' && i > 1 && !frames.at(-1).loading) break;
			await pause(2);
		}
		return { frames, events: state.events, warnings: state.result.warnings.map(String) };
	},

	setBudget({ pointBudget, memoryBudget, densitySize, minNodePixels }) {
		if (pointBudget !== undefined) state.cloud.pointBudget = pointBudget;
		if (minNodePixels !== undefined) state.cloud.minNodePixels = minNodePixels;
		if (memoryBudget !== undefined) state.cloud.memoryBudget = memoryBudget;
		if (densitySize !== undefined) state.cloud.densitySize = densitySize;
		return frame();
	},

	image() {
		frame();
		return readPixels(state.renderer);
	},

	/** Disposes the cloud; then frames on, counting requests and GPU geometries. */
	async dispose() {
		const before = state.renderer.info.memory.geometries;
		state.cloud.dispose();
		const requested = state.requests.length;
		for (let i = 0; i < 5; i++) {
			state.cloud.update(state.camera, state.renderer);
			state.renderer.render(state.result.scene, state.camera);
			await pause(20);
		}
		return {
			before,
			after: state.renderer.info.memory.geometries,
			newRequests: state.requests.length - requested,
			children: state.cloud.children.length,
			stats: state.cloud.stats,
		};
	},

	/**
	 * Widths in pixels of single splats of a densitySize material with the drawn
	 * tree `tree` over the cube that `cubeFromWorld` maps to [0, 1]³, each point
	 * drawn alone, the camera at the origin looking down −z.
	 */
	splatWidths({ tree, cubeFromWorld, points, scale = 2, size = 64 }) {
		const renderer = getRenderer({ width: size, height: size });
		renderer.setClearColor(0x000000, 1);
		const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 1000);
		camera.updateMatrixWorld(true);
		const material = new PointPropertiesMaterial({ densitySize: true, densitySizeScale: scale });
		material.setDensityTree(tree, new THREE.Matrix4().fromArray(cubeFromWorld));
		const widths = points.map((point) => {
			const geometry = new THREE.BufferGeometry();
			geometry.setAttribute('position', new THREE.Float32BufferAttribute(point, 3));
			const scene = new THREE.Scene();
			scene.add(new THREE.Points(geometry, material));
			renderer.render(scene, camera);
			const { data, width } = readPixels(renderer);
			const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
			const ndc = new THREE.Vector3().fromArray(point).project(camera);
			const row = Math.min(size - 1, Math.floor(((1 - ndc.y) / 2) * size));
			let lit = 0;
			for (let x = 0; x < width; x++) if (bytes[(row * width + x) * 4] > 128) lit++;
			geometry.dispose();
			return lit;
		});
		material.dispose();
		return { widths, projection: camera.projectionMatrix.toArray() };
	},
});
