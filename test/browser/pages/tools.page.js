// Point-cloud tools in the browser: attribute colours, clipping, picking and
// eye-dome lighting on scenes described in JSON by the tests (test/browser/tools-*.test.js).
import * as THREE from 'three';
import {
	EyeDomeLighting,
	PointCloudClipping,
	PointPicker,
	PointPropertiesMaterial,
} from '@pointprops/pointprops-material';
import { X3DLoader } from '@pointprops/x3d-loader';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

const TYPES = { Uint8: Uint8Array, Uint16: Uint16Array, Int16: Int16Array, Float32: Float32Array };

function buildCamera(spec, aspect) {
	const camera =
		spec.type === 'perspective'
			? new THREE.PerspectiveCamera(spec.fov, aspect, spec.near, spec.far)
			: new THREE.OrthographicCamera(
					spec.left,
					spec.right,
					spec.top,
					spec.bottom,
					spec.near,
					spec.far,
				);
	camera.position.fromArray(spec.position ?? [0, 0, 0]);
	if (spec.up) camera.up.fromArray(spec.up);
	if (spec.lookAt) camera.lookAt(...spec.lookAt);
	camera.updateMatrixWorld();
	return camera;
}

/** clouds: [{ name, positions, origin?, attributes?: { name: { type, values, itemSize?, normalized? } }, material?, hidden?: number[], keepArrays? }] */
function buildCloud(cloud) {
	const geometry = new THREE.BufferGeometry();
	geometry.setAttribute('position', new THREE.Float32BufferAttribute(cloud.positions, 3));
	for (const [name, { type, values, itemSize = 1, normalized = false }] of Object.entries(
		cloud.attributes ?? {},
	)) {
		geometry.setAttribute(
			name,
			new THREE.BufferAttribute(new TYPES[type](values), itemSize, normalized),
		);
	}
	geometry.computeBoundingSphere();
	const material = new PointPropertiesMaterial(cloud.material ?? {});
	for (const c of cloud.hidden ?? []) material.classificationPalette.setVisible(c, false);
	const points = new THREE.Points(geometry, material);
	points.name = cloud.name ?? '';
	points.position.fromArray(cloud.origin ?? [0, 0, 0]);
	if (cloud.releaseArrays) {
		for (const attribute of Object.values(geometry.attributes))
			attribute.onUpload(function () {
				this.array = null;
			});
	}
	return points;
}

/** meshes: [{ name, width, height, position, rotation?, color }] (unlit planes facing +z) */
function buildMesh(mesh) {
	const object = new THREE.Mesh(
		new THREE.PlaneGeometry(mesh.width, mesh.height),
		new THREE.MeshBasicMaterial({ color: mesh.color ?? 0xffffff, side: THREE.DoubleSide }),
	);
	object.name = mesh.name ?? '';
	object.position.fromArray(mesh.position ?? [0, 0, 0]);
	if (mesh.rotation) object.rotation.fromArray(mesh.rotation);
	return object;
}

function buildScene(description) {
	const scene = new THREE.Scene();
	if (description.background !== undefined)
		scene.background = new THREE.Color(description.background);
	const camera = buildCamera(description.camera, description.width / description.height);
	for (const cloud of description.clouds ?? []) scene.add(buildCloud(cloud));
	for (const mesh of description.meshes ?? []) scene.add(buildMesh(mesh));
	return { scene, camera };
}

function applyClipping(scene, renderer, spec) {
	if (!spec) return null;
	const clipping = new PointCloudClipping({ mode: spec.mode ?? 'inside' });
	for (const box of spec.boxes ?? []) {
		const matrix = box.matrix ? new THREE.Matrix4().fromArray(box.matrix) : new THREE.Matrix4();
		clipping.addBox(
			new THREE.Box3(new THREE.Vector3(...box.min), new THREE.Vector3(...box.max)),
			matrix,
		);
	}
	for (const [x, y, z, constant] of spec.planes ?? [])
		clipping.addPlane(new THREE.Plane(new THREE.Vector3(x, y, z), constant));
	clipping.apply(scene, renderer);
	return clipping;
}

const edls = new Map(); // by neighbour count
const warnings = [];
const consoleWarn = console.warn.bind(console);
console.warn = (...args) => {
	warnings.push(args.map(String).join(' '));
	consoleWarn(...args);
};

function prepare(description) {
	const renderer = getRenderer({ width: description.width, height: description.height });
	renderer.setClearColor(description.clearColor ?? 0x000000, 1);
	renderer.localClippingEnabled = false;
	const built = buildScene(description);
	applyClipping(built.scene, renderer, description.clipping);
	return { renderer, ...built };
}

function draw(renderer, scene, camera, edlOptions) {
	if (edlOptions) {
		const neighbours = edlOptions.neighbours ?? 4;
		if (!edls.has(neighbours)) edls.set(neighbours, new EyeDomeLighting(renderer, { neighbours }));
		const edl = edls.get(neighbours);
		edl.strength = edlOptions.strength ?? 1;
		edl.radius = edlOptions.radius ?? 1.4;
		edl.render(scene, camera);
	} else {
		renderer.render(scene, camera);
	}
}

function dispose(scene) {
	scene.traverse((object) => {
		object.geometry?.dispose();
		object.material?.dispose?.();
	});
}

/** Renders and reads back; also the camera matrices (for the tests' float64 projections). */
function render(description) {
	warnings.length = 0;
	const { renderer, scene, camera } = prepare(description);
	draw(renderer, scene, camera, description.edl);
	const image = readPixels(renderer);
	dispose(scene);
	return {
		image,
		warnings: [...warnings],
		projection: camera.projectionMatrix.toArray(),
		view: camera.matrixWorldInverse.toArray(),
	};
}

function serialize(hit) {
	if (!hit) return null;
	return {
		kind: hit.kind,
		name: hit.object.name,
		index: hit.index,
		position: hit.position.toArray(),
		attributes: hit.attributes,
		pixel: hit.pixel,
		source: hit.source,
	};
}

/** Renders once (as an app would), then picks at each CSS pixel [x, y]. */
function pick(description, cursors) {
	const { renderer, scene, camera } = prepare(description);
	draw(renderer, scene, camera, description.edl);
	const picker = new PointPicker(renderer, { radius: description.pickRadius ?? 2 });
	const hits = cursors.map(([x, y]) => serialize(picker.pick(scene, camera, x, y)));
	picker.dispose();
	dispose(scene);
	return hits;
}

/** Loads an X3D file with X3DLoader (CPU arrays released unless keepBinaryData), renders, picks. */
async function loadAndPick(
	url,
	{ width, height, camera: cameraSpec, keepBinaryData = false, pickRadius = 2 },
	cursors,
) {
	const renderer = getRenderer({ width, height });
	renderer.setClearColor(0x000000, 1);
	const loader = new X3DLoader().setOptions({ keepBinaryData });
	const result = await loader.loadAsync(url);
	const scene = result.scene;
	const camera = buildCamera(cameraSpec, width / height);
	renderer.render(scene, camera);
	const picker = new PointPicker(renderer, { radius: pickRadius });
	const hits = cursors.map(([x, y]) => serialize(picker.pick(scene, camera, x, y)));
	const image = readPixels(renderer);
	picker.dispose();
	dispose(scene);
	return {
		hits,
		image,
		projection: camera.projectionMatrix.toArray(),
		view: camera.matrixWorldInverse.toArray(),
	};
}

expose({ render, pick, loadAndPick });
