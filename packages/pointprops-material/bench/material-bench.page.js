// Browser half of material-bench.js: one point cloud, one camera path, one
// scene per configuration; frames are timed render + 1×1 readPixels (which
// waits for the GPU, docs/design.md §5), interleaved across configurations.
import * as THREE from 'three';
import {
	EyeDomeLighting,
	PointCloudClipping,
	PointPicker,
	PointPropertiesMaterial,
} from '../src/index.js';
import { expose, getRenderer } from '../../../test/harness/page.js';

/** A deterministic cloud in the box [-1, 1]³ with colours and unit normals. */
function cloudGeometry(count) {
	let seed = 12345;
	const random = () => ((seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
	const positions = new Float32Array(count * 3);
	const colors = new Float32Array(count * 3);
	const normals = new Float32Array(count * 3);
	// Survey attributes as x3d-pack writes them (non-normalized integers).
	const classification = new Uint8Array(count);
	const intensity = new Uint16Array(count);
	for (let i = 0; i < count; i++) {
		classification[i] = Math.floor((random() * 0.5 + 0.5) * 19);
		intensity[i] = Math.floor((random() * 0.5 + 0.5) * 65535);
	}
	for (let i = 0; i < count * 3; i += 3) {
		positions.set([random(), random(), random()], i);
		colors.set([random() * 0.5 + 0.5, random() * 0.5 + 0.5, random() * 0.5 + 0.5], i);
		const n = new THREE.Vector3(random(), random(), random() + 2).normalize();
		normals.set([n.x, n.y, n.z], i);
	}
	const geometry = new THREE.BufferGeometry();
	geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
	geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
	geometry.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
	geometry.setAttribute('classification', new THREE.BufferAttribute(classification, 1));
	geometry.setAttribute('intensity', new THREE.BufferAttribute(intensity, 1));
	geometry.computeBoundingSphere();
	return geometry;
}

/** A 16 × 16 grey disc with transparent corners, like the thesis's sprite. */
function spriteTexture() {
	const size = 16;
	const data = new Uint8Array(size * size * 4);
	for (let y = 0; y < size; y++) {
		for (let x = 0; x < size; x++) {
			const inside = Math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) < size / 2;
			data.set([200, 200, 200, inside ? 255 : 0], (y * size + x) * 4);
		}
	}
	const texture = new THREE.DataTexture(data, size, size);
	texture.colorSpace = THREE.SRGBColorSpace;
	texture.needsUpdate = true;
	return texture;
}

function configurations(size) {
	const fixedSize = { pointSizeScaleFactor: size, pointSizeMinValue: 0, pointSizeMaxValue: size };
	const lit = (parameters) => ({
		...fixedSize,
		lighting: 'sphere',
		color: 0xc0c0c0,
		specular: 0x404040,
		...parameters,
	});
	const points = (parameters) => new PointPropertiesMaterial({ ...fixedSize, ...parameters });
	return [
		{
			name: 'three PointsMaterial',
			material: new THREE.PointsMaterial({ size, sizeAttenuation: false }),
		},
		{ name: 'all features off', material: points({}) },
		{ name: 'round', material: points({ shape: 'round' }) },
		{ name: 'texture', material: points({ map: spriteTexture() }) },
		{ name: 'texture, alpha-tested', material: points({ map: spriteTexture(), alphaTest: 0.5 }) },
		{ name: 'vertex colours', material: points({ vertexColors: true }) },
		{ name: 'sphere lighting, 1 light', material: new PointPropertiesMaterial(lit()), lights: 1 },
		{ name: 'sphere lighting, 2 lights', material: new PointPropertiesMaterial(lit()), lights: 2 },
		{ name: 'sphere lighting, 4 lights', material: new PointPropertiesMaterial(lit()), lights: 4 },
		{ name: 'normal lighting, 1 light', material: points({ lighting: 'normals' }), lights: 1 },
		{ name: 'sphere depth', material: points({ shape: 'round', depth: 'sphere' }) },
		{ name: 'classification colours', material: points({ colorBy: 'classification' }) },
		{
			name: 'classification, 3 classes hidden',
			material: hidden(points({ colorBy: 'classification' }), [2, 5, 9]),
		},
		{
			name: 'intensity, gamma 0.5',
			material: points({ colorBy: 'intensity', intensityGamma: 0.5 }),
		},
		{
			name: 'elevation, viridis',
			material: points({ colorBy: 'elevation', elevationRange: [-1, 1] }),
		},
		{
			name: 'attribute, user stops (uneven)',
			material: points({
				colorBy: 'attribute',
				colorAttribute: 'intensity',
				attributeRange: [0, 65535],
				gradient: [
					[0, 0x0000ff],
					[0.2, 0x00ff00],
					[0.7, 0xffff00],
					[1, 0xff0000],
				],
			}),
		},
		{
			name: 'vertex colours + elevation, blend 0.5',
			material: points({ vertexColors: true, colorBy: 'elevation', attributeColorWeight: 0.5 }),
		},
		{ name: 'clipping box (6 planes)', material: points({}), clip: 'inside' },
		{ name: 'clipping box, outside', material: points({}), clip: 'outside' },
		{ name: 'EDL', material: points({}), edl: 4 },
		{ name: 'EDL 8 neighbours', material: points({}), edl: 8 },
		{
			name: 'EDL round + sphere depth',
			material: points({ shape: 'round', depth: 'sphere' }),
			edl: 4,
		},
		{ name: 'pick (after the frame)', material: points({}), pick: true },
		{
			name: 'thesis: round + texture + sphere, 1 light',
			material: new PointPropertiesMaterial(lit({ shape: 'round', map: spriteTexture() })),
			lights: 1,
		},
	];
}

function hidden(material, classes) {
	for (const c of classes) material.classificationPalette.setVisible(c, false);
	return material;
}

function buildScene(geometry, { material, lights = 0, clip }) {
	const scene = new THREE.Scene();
	scene.add(new THREE.Points(geometry, material));
	scene.add(new THREE.AmbientLight(0xffffff, 0.2));
	if (clip) {
		// A box holding about half the cloud.
		const box = new THREE.Box3(
			new THREE.Vector3(-0.8, -0.8, -0.8),
			new THREE.Vector3(0.8, 0.8, 0.8),
		);
		new PointCloudClipping({ mode: clip }).addBox(box).apply(scene);
	}
	for (let i = 0; i < lights; i++) {
		const light = new THREE.DirectionalLight(0xffffff, 1 / lights);
		light.position.set(Math.cos(i), Math.sin(i), 1);
		scene.add(light);
	}
	return scene;
}

function run({ points, frames, size, width, height, only }) {
	const renderer = getRenderer({ width, height });
	renderer.setClearColor(0x000000, 1);
	renderer.localClippingEnabled = true;
	const edls = {
		4: new EyeDomeLighting(renderer),
		8: new EyeDomeLighting(renderer, { neighbours: 8 }),
	};
	const picker = new PointPicker(renderer);
	const gl = renderer.getContext();
	const pixel = new Uint8Array(4);
	const geometry = cloudGeometry(points);
	const camera = new THREE.PerspectiveCamera(60, width / height, 0.01, 100);
	const chosen = configurations(size).filter(({ name }) => !only || only.includes(name));
	const setups = chosen.map((setup) => ({
		...setup,
		scene: buildScene(geometry, setup),
		times: [],
	}));

	const frame = (setup) => {
		const start = performance.now();
		if (setup.edl) edls[setup.edl].render(setup.scene, camera);
		else renderer.render(setup.scene, camera);
		gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
		if (!setup.pick) return performance.now() - start;
		// The pick alone: an id pass around the canvas centre and its read-back.
		const pickStart = performance.now();
		picker.pick(setup.scene, camera, width / 2, height / 2);
		return performance.now() - pickStart;
	};
	// The thesis's path: along the bounding box's diagonal, from outside to the far corner.
	for (let i = 0; i < frames; i++) {
		const t = frames > 1 ? i / (frames - 1) : 0;
		camera.position.set(-2.5 + 3 * t, -2.5 + 3 * t, 2.5 - 3 * t);
		camera.lookAt(1, 1, -1);
		camera.updateMatrixWorld();
		// Rotate who goes first, so no configuration always follows the camera move.
		for (let k = 0; k < setups.length; k++) {
			const setup = setups[(i + k) % setups.length];
			setup.times.push(frame(setup));
		}
	}
	return {
		renderer: gl.getParameter(
			gl.getExtension('WEBGL_debug_renderer_info')?.UNMASKED_RENDERER_WEBGL ?? gl.RENDERER,
		),
		results: setups.map(({ name, times }) => ({ name, times })),
	};
}

expose({ run });
