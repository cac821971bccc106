// Loads BinaryGeometry scenes served by the test and renders them with a camera
// the test knows, so that it can predict every point's pixel.
import * as THREE from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { expose, getRenderer, renderAndRead } from '../../harness/page.js';

function makeCamera({ position, target, fov, near, far }, width, height) {
	const camera = new THREE.PerspectiveCamera(fov, width / height, near, far);
	camera.position.fromArray(position);
	camera.lookAt(new THREE.Vector3().fromArray(target));
	camera.updateMatrixWorld(true);
	return camera;
}

expose({
	/** The camera's matrices (float64), for the test to place points at pixel centres. */
	cameraMatrices({ camera, width, height }) {
		const made = makeCamera(camera, width, height);
		return { projection: made.projectionMatrix.toArray(), view: made.matrixWorldInverse.toArray() };
	},

	/** Loads `url`, renders it (optionally with a directional light from +z), reads the pixels. */
	async render({ url, camera, width, height, options = {}, light = false }) {
		const loader = new X3DLoader().setOptions(options);
		const result = await loader.loadAsync(url);
		const renderer = getRenderer({ width, height });
		renderer.setClearColor(0x000000, 1);
		const made = makeCamera(camera, width, height);
		if (light) {
			// X3D intensity 1 is π in three.js's units (see ARCHITECTURE.md).
			const directional = new THREE.DirectionalLight(0xffffff, Math.PI);
			directional.position.set(0, 0, 1);
			result.scene.add(directional);
		}
		const materials = [];
		result.scene.traverse((o) => o.material && materials.push(o.material.type));
		const pixels = renderAndRead(renderer, result.scene, made);
		const drawn = [];
		result.scene.traverse((o) => {
			if (o.isPoints || o.isMesh) {
				const position = o.geometry.attributes.position;
				drawn.push({
					released: (position.data ?? position).array === null,
					normalized: position.normalized,
				});
			}
		});
		return {
			pixels,
			warnings: result.warnings.map(String),
			stats: result.stats,
			materials,
			drawn,
			glErrors: renderer.getContext().getError(),
		};
	},
});
