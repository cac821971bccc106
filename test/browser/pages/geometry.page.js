// Loads X3D text sent by the geometry tests with the X3DLoader, renders it with
// the camera the test describes and sends the pixels back.
import * as THREE from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

/**
 * @param {object} description
 *   { x3d, width, height, clearColor, camera: { fov, near, far, position, lookAt },
 *     light?: { direction, intensity, color } }  (added when the loader gives no lights: X3D's conventions, intensity·π)
 */
async function render(description) {
	const result = await new X3DLoader().parse(description.x3d, '', 'geometry.x3d');
	const { width, height } = description;
	const renderer = getRenderer({ width, height });
	renderer.setClearColor(
		new THREE.Color().setRGB(...description.clearColor, THREE.SRGBColorSpace),
		1,
	);
	const scene = result.scene;
	let addedLight = false;
	if (result.lights.length === 0 && description.light) {
		// Lights may be another handler's: this is X3D's DirectionalLight by the loader's conventions.
		const { direction, intensity, color } = description.light;
		const light = new THREE.DirectionalLight(
			new THREE.Color().setRGB(...color, THREE.SRGBColorSpace),
			intensity * Math.PI,
		);
		light.position.set(-direction[0], -direction[1], -direction[2]);
		light.target.position.set(0, 0, 0);
		scene.add(light, light.target);
		addedLight = true;
	}
	const { fov, near, far, position, lookAt } = description.camera;
	const camera = new THREE.PerspectiveCamera(fov, width / height, near, far);
	camera.position.set(...position);
	camera.lookAt(...lookAt);
	camera.updateMatrixWorld();
	renderer.render(scene, camera);
	const types = [];
	scene.traverse((o) => {
		if (o.isMesh || o.isLine || o.isPoints)
			types.push(`${o.type}:${o.geometry.userData.x3d?.type}`);
	});
	return {
		image: readPixels(renderer),
		warnings: result.warnings.map(String),
		lights: result.lights.length,
		addedLight,
		drawn: types,
	};
}

expose({ render });
