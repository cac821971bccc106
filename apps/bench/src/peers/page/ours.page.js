// The peer pages of this project and of three.js: X3DLoader on the text or the
// BinaryGeometry scene (what the loader builds for it, at its defaults), or
// three.js PointsMaterial on the same points as Float32 (1 px, no attenuation, as
// the baselines'), drawn by a WebGLRenderer at its defaults (no antialiasing).
import { Points, PointsMaterial, Scene } from 'three';
import { applyViewpointAspect, X3DLoader } from '@pointprops/x3d-loader';
import { getRenderer } from '../../../../../test/harness/page.js';
import { cameraRig, fetchBinary, float32Points } from '../../page/objects.js';
import { config, createDriver } from './driver.js';

// Where the load time goes: the bundle parsed and run, the scene built, the first frame.
const timings = { scriptStart: performance.now() };
const driver = createDriver();

async function loadX3D(url) {
	const result = await new X3DLoader().loadAsync(url);
	const transform = result.scene.getObjectByName('vp0Trans');
	const camera = result.cameras[0];
	if (!transform || !camera)
		throw new Error(`peers: ${url} has no Viewpoint in Transform vp0Trans`);
	applyViewpointAspect(camera, config.width / config.height);
	const materials = new Set();
	result.scene.traverse((object) => object.isPoints && materials.add(object.material.type));
	return {
		scene: result.scene,
		camera,
		transform,
		materials: [...materials],
		warnings: result.warnings.map(String),
	};
}

async function loadThree({ coord, color, box }) {
	const codes = await fetchBinary(coord, Int16Array);
	const colors = await fetchBinary(color, Uint8Array);
	const { geometry } = float32Points(codes, colors, box);
	const scene = new Scene();
	const rig = cameraRig(config.path, config.width / config.height);
	scene.add(rig.rig);
	scene.add(
		new Points(
			geometry,
			new PointsMaterial({ vertexColors: true, size: 1, sizeAttenuation: false }),
		),
	);
	return {
		scene,
		camera: rig.camera,
		transform: rig.rig,
		materials: ['PointsMaterial'],
		warnings: [],
	};
}

async function start() {
	const renderer = getRenderer({ width: config.width, height: config.height });
	renderer.setClearColor(0x000000, 1);
	const view =
		config.engine === 'three' ? await loadThree(config.cloud) : await loadX3D(config.url);
	timings.built = performance.now();
	const render = () => renderer.render(view.scene, view.camera);
	render();
	if (!driver.frameEnded(renderer.getContext())) {
		throw new Error(`peers: the first frame of ${config.url ?? 'the points'} shows no point`);
	}
	driver.ready({
		gl: () => renderer.getContext(),
		setTranslation: (translation) => view.transform.position.fromArray(translation),
		render,
		describe: () => ({ materials: view.materials, warnings: view.warnings, timings }),
	});
}

start().catch((error) => driver.fail(error));
