// The loader's half of the X_ITE parity test: a scene from its first Viewpoint
// (or X3D's default one) with X3D's headlight, at the default colour model, read
// back twice: as drawn, and with everything drawn hidden (the background alone).
import * as THREE from 'three';
import { X3DLoader, applyViewpointAspect } from '@pointprops/x3d-loader';
import { expose, readPixels } from '../../harness/page.js';

let renderer;

expose({
	async render(url, size, options = {}) {
		renderer ??= new THREE.WebGLRenderer({
			antialias: false,
			alpha: true,
			preserveDrawingBuffer: true,
			premultipliedAlpha: false,
		});
		renderer.setPixelRatio(1);
		renderer.setSize(size, size);
		const result = await new X3DLoader().setOptions(options).loadAsync(url);
		const { scene } = result;
		let camera = result.cameras[0];
		if (camera) applyViewpointAspect(camera, 1);
		else {
			camera = new THREE.PerspectiveCamera(45, 1, 0.1, 10000); // X3D's default Viewpoint
			camera.position.set(0, 0, 10);
			scene.add(camera);
		}
		result.attachHeadlight(camera);
		scene.updateMatrixWorld(true);
		renderer.setClearColor(0x000000, 0);
		renderer.render(scene, camera);
		const full = readPixels(renderer);
		// The background alone: everything drawn hidden.
		scene.traverse((object) => {
			if (object.isMesh || object.isPoints || object.isLine) object.visible = false;
		});
		renderer.render(scene, camera);
		const background = readPixels(renderer);
		return { full, background, warnings: result.warnings.map(String) };
	},
});
