// Renders an X3D scene from its first Viewpoint (or X3D's default one), once
// with everything and once with nothing drawn, so the test can tell what the
// scene draws whatever its background.
import * as THREE from 'three';
import { X3DLoader, applyViewpointAspect } from '@pointprops/x3d-loader';
import { expose, getRenderer, renderAndRead } from '../../harness/page.js';

expose({
	async render(url, size) {
		const result = await new X3DLoader().loadAsync(url);
		const renderer = getRenderer({ width: size, height: size });
		renderer.setClearColor(0x000000, 1);
		const { scene } = result;
		let camera = result.cameras[0];
		if (camera) {
			applyViewpointAspect(camera, 1);
		} else {
			// X3D's default viewpoint: at (0, 0, 10) looking down −Z, fieldOfView π/4.
			camera = new THREE.PerspectiveCamera(45, 1, 0.1, 10000);
			camera.position.set(0, 0, 10);
			scene.add(camera);
		}
		result.attachHeadlight(camera);
		scene.updateMatrixWorld(true);
		const full = renderAndRead(renderer, scene, camera);
		const drawn = [];
		scene.traverse((object) => {
			if ((object.isMesh || object.isPoints || object.isLine) && object.visible) drawn.push(object);
		});
		for (const object of drawn) object.visible = false;
		const empty = renderAndRead(renderer, scene, camera);
		return { full, empty, drawCalls: result.stats.drawCalls };
	},
});
