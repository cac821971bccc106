// The rendered view: renderer, one camera the user drives (OrbitControls), the
// loaded X3D scene, its animations, the bound Viewpoint, the headlight and the
// stats.js panels. The X3D Viewpoints stay in the scene graph (animations move
// them); the view camera copies the bound one whenever it moves.
import {
	AnimationMixer,
	Box3,
	Color,
	DirectionalLight,
	Matrix4,
	PerspectiveCamera,
	Quaternion,
	Scene,
	Sphere,
	Timer,
	Vector3,
	WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import Stats from 'stats.js';
import { applyViewpointAspect, playX3DAnimations } from '@pointprops/x3d-loader';

const X3D_BLACK = new Color(0x000000); // X3D's background without a Background node

const _position = new Vector3();
const _quaternion = new Quaternion();
const _scale = new Vector3();
const _forward = new Vector3();
const _toCenter = new Vector3();
const _box = new Box3();

export class SceneView {
	/** @param {HTMLElement} container  the canvas fills it */
	constructor(container) {
		this.container = container;
		this.renderer = new WebGLRenderer({ antialias: true });
		this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
		container.append(this.renderer.domElement);

		this.scene = new Scene();
		this.camera = defaultViewpointCamera();
		this.controls = new OrbitControls(this.camera, this.renderer.domElement);
		this.controls.enableDamping = true;
		/** Bounding sphere of what is drawn: near/far planes and framing. */
		this.bounds = new Sphere(new Vector3(), 1);

		/** @type {import('@pointprops/x3d-loader').X3DResult | null} */
		this.result = null;
		/** @type {import('./tools/point-tools.js').PointTools | null} draws instead of renderer.render when set */
		this.tools = null;
		/** @type {import('three').Camera | null} the bound X3D Viewpoint, or null when framing all */
		this.viewpoint = null;
		this.headlight = null;
		this.mixer = null;
		this.playing = true;
		this.timer = new Timer();
		this.lastViewpointMatrix = new Matrix4();

		this.stats = [0, 1].map((panel) => {
			const stats = new Stats();
			stats.showPanel(panel); // FPS, MS
			stats.dom.style.cssText = 'position:relative;cursor:pointer;opacity:0.9';
			return stats;
		});
		const statsBox = document.createElement('div');
		statsBox.className = 'stats';
		statsBox.append(...this.stats.map((stats) => stats.dom));
		container.append(statsBox);

		new ResizeObserver(() => this.resize()).observe(container);
		this.resize();
		this.renderer.setAnimationLoop((time) => this.frame(time));
	}

	/** Shows a loaded scene in place of the previous one, which is disposed of. */
	show(result) {
		this.clear();
		this.result = result;
		this.scene = result.scene;
		const background = result.background;
		this.scene.background = background?.texture ?? background?.color.clone() ?? X3D_BLACK.clone();
		this.scene.add(this.camera);
		this.headlight = result.attachHeadlight(this.camera) ?? switchedOffHeadlight(this.camera);

		_box.setFromObject(this.scene, false);
		if (_box.isEmpty()) this.bounds.set(new Vector3(), 1);
		else _box.getBoundingSphere(this.bounds);
		this.bounds.radius = Math.max(this.bounds.radius, 1e-6);

		this.mixer = new AnimationMixer(this.scene);
		// X3D starts enabled TimeSensors; the play button pauses and resumes them all.
		this.actions = playX3DAnimations(this.mixer, result, { play: 'enabled' });
		this.bindViewpoint(result.cameras.length ? 0 : -1);
	}

	/** Makes Viewpoint `index` of result.cameras the view; -1 frames the whole scene. */
	bindViewpoint(index) {
		const viewpoint = this.result?.cameras[index] ?? null;
		this.viewpoint = viewpoint;
		// A copy of the Viewpoint's camera (perspective or orthographic, X3D fieldOfView and
		// all) that OrbitControls may move without moving the Viewpoint.
		this.#useCamera(viewpoint ? viewpoint.clone(false) : defaultViewpointCamera());
		if (viewpoint) {
			viewpoint.updateWorldMatrix(true, false);
			this.lastViewpointMatrix.copy(viewpoint.matrixWorld);
			this.#moveTo(viewpoint);
		} else {
			this.#frameAll();
		}
	}

	/** Plays the animations from their start. */
	restartAnimations() {
		for (const action of this.actions) action.reset().play();
	}

	setPlaying(playing) {
		this.playing = playing;
	}

	setPixelRatio(ratio) {
		this.renderer.setPixelRatio(ratio);
		this.resize();
	}

	resize() {
		const width = Math.max(1, this.container.clientWidth);
		const height = Math.max(1, this.container.clientHeight);
		this.renderer.setSize(width, height);
		applyViewpointAspect(this.camera, width / height);
	}

	/**
	 * Renders now (the animation loop also does, every frame); through `tools` (EDL, labels)
	 * when set. Streaming clouds choose their nodes first.
	 */
	render() {
		this.#fitClippingPlanes();
		for (const cloud of this.result?.pointClouds ?? []) cloud.update(this.camera, this.renderer);
		if (this.tools) this.tools.render(this.scene, this.camera);
		else this.renderer.render(this.scene, this.camera);
		this.onRender?.();
	}

	frame(time) {
		for (const stats of this.stats) stats.begin();
		this.timer.update(time);
		if (this.mixer && this.playing) this.mixer.update(this.timer.getDelta());
		this.#followViewpoint();
		this.controls.update(this.timer.getDelta());
		this.render();
		for (const stats of this.stats) stats.end();
	}

	/** Releases the GPU resources of the shown scene. */
	clear() {
		// Streaming clouds stop fetching and free their GPU buffers.
		for (const cloud of this.result?.pointClouds ?? []) cloud.dispose();
		this.mixer?.stopAllAction();
		this.mixer = null;
		this.actions = [];
		if (this.scene.background?.isTexture) this.scene.background.dispose();
		this.scene.traverse((object) => {
			object.geometry?.dispose();
			for (const material of [object.material ?? []].flat()) {
				for (const value of [
					...Object.values(material),
					...Object.values(material.uniforms ?? {}).map((uniform) => uniform.value),
				])
					if (value?.isTexture) value.dispose();
				material.dispose();
			}
		});
		this.camera.removeFromParent();
		this.headlight?.removeFromParent();
		this.headlight?.target.removeFromParent();
		this.headlight?.dispose();
		this.headlight = null;
		this.viewpoint = null;
		this.result = null;
		this.scene = new Scene();
	}

	// An animated Viewpoint (the thesis's camera flight) carries the view with it.
	#followViewpoint() {
		const viewpoint = this.viewpoint;
		if (!viewpoint) return;
		viewpoint.updateWorldMatrix(true, false);
		if (viewpoint.matrixWorld.equals(this.lastViewpointMatrix)) return;
		this.lastViewpointMatrix.copy(viewpoint.matrixWorld);
		this.#moveTo(viewpoint);
	}

	#useCamera(camera) {
		const previous = this.camera;
		camera.zoom = 1;
		if (this.headlight) camera.add(this.headlight, this.headlight.target);
		previous.removeFromParent();
		this.scene.add(camera);
		this.camera = camera;
		this.controls.object = camera;
		this.resize();
	}

	#moveTo(viewpoint) {
		viewpoint.matrixWorld.decompose(_position, _quaternion, _scale);
		this.camera.position.copy(_position);
		this.camera.quaternion.copy(_quaternion);
		// Orbit about the point of the view line nearest the scene's centre.
		_forward.set(0, 0, -1).applyQuaternion(_quaternion);
		const along = _forward.dot(_toCenter.subVectors(this.bounds.center, _position));
		const distance = along > 0 ? along : this.bounds.radius;
		this.controls.target.copy(_position).addScaledVector(_forward, distance);
		this.controls.update();
	}

	// X3D's default view: along −Z, the whole scene in sight.
	#frameAll() {
		const halfFov = this.camera.userData.x3d.fieldOfView / 2; // of the viewport's smaller side
		const distance = this.bounds.radius / Math.sin(halfFov);
		this.controls.target.copy(this.bounds.center);
		this.camera.position.copy(this.bounds.center).add(new Vector3(0, 0, distance));
		this.camera.quaternion.identity();
		this.controls.update();
	}

	// Near and far planes that hold the scene's bounds, wherever the user has flown.
	#fitClippingPlanes() {
		if (this.viewpoint?.userData.x3d?.clipping?.automatic === false) return; // the file chose them
		const { center, radius } = this.bounds;
		const distance = this.camera.position.distanceTo(center);
		const far = (distance + radius) * 1.01;
		const near = Math.max(distance - radius, far * 1e-4) * 0.99;
		if (near === this.camera.near && far === this.camera.far) return;
		this.camera.near = near;
		this.camera.far = far;
		this.camera.updateProjectionMatrix();
	}
}

/** A camera as X3D's default Viewpoint has it: fieldOfView π/4, looking along −Z. */
function defaultViewpointCamera() {
	const camera = new PerspectiveCamera();
	camera.userData.x3d = { fieldOfView: Math.PI / 4 };
	return camera;
}

// The headlight a NavigationInfo switched off, for the GUI to switch on: X3D's
// intensity 1 along the view (π in three.js's units, as the loader's own).
function switchedOffHeadlight(camera) {
	const light = new DirectionalLight(0xffffff, Math.PI);
	light.name = 'X3D headlight';
	light.visible = false;
	light.target.position.set(0, 0, -1);
	camera.add(light, light.target);
	return light;
}
