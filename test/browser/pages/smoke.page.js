// A red triangle and a green 9 px point in front of an orthographic camera.
import * as THREE from 'three';
import { expose, getRenderer, renderAndRead } from '../../harness/page.js';

expose({
	triangleAndPoint() {
		const renderer = getRenderer({ width: 64, height: 64 });
		renderer.setClearColor(0x000000, 1);
		const scene = new THREE.Scene();
		const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
		camera.position.z = 5;

		const triangle = new THREE.BufferGeometry();
		triangle.setAttribute(
			'position',
			new THREE.Float32BufferAttribute([-1, -1, 0, 0, -1, 0, -1, 0, 0], 3),
		);
		scene.add(new THREE.Mesh(triangle, new THREE.MeshBasicMaterial({ color: 0xff0000 })));

		const point = new THREE.BufferGeometry();
		point.setAttribute('position', new THREE.Float32BufferAttribute([0.515625, 0.515625, 0], 3));
		const pointMaterial = new THREE.PointsMaterial({
			color: 0x00ff00,
			size: 9,
			sizeAttenuation: false,
		});
		scene.add(new THREE.Points(point, pointMaterial));

		return renderAndRead(renderer, scene, camera);
	},
});
