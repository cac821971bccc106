// lil-gui folder for the lights: the headlight, the scene's first
// DirectionalLight (or one the viewer adds, dark until its intensity is raised,
// so a scene first looks as its file says) and the ambient light. Values are in
// X3D's units; three.js's are π times larger (ARCHITECTURE.md, "Lights").
import { AmbientLight, DirectionalLight, Vector3 } from 'three';

const X3D_MATERIAL_AMBIENT = 0.2; // Material's default ambientIntensity

const _origin = new Vector3();
const _target = new Vector3();

/**
 * @param {import('lil-gui').GUI} gui
 * @param {import('./scene-view.js').SceneView} view  a scene is shown
 * @returns {import('lil-gui').GUI} the folder
 */
export function addLightControls(gui, view) {
	const { scene, headlight } = view;
	const sceneLights = view.result.lights;
	const light =
		sceneLights.find((candidate) => candidate.isDirectionalLight && candidate !== headlight) ??
		addViewerLight(scene, new DirectionalLight(0xffffff, 0), 'viewer directional light');
	const ambient =
		sceneLights.find((candidate) => candidate.isAmbientLight) ??
		addViewerLight(scene, new AmbientLight(0xffffff, 0), 'viewer ambient light');

	// The loader's AmbientLight is π · m · Σ ambientIntensity (m: the Materials' ambientIntensity).
	const materialAmbient = ambient.userData.x3d?.materialAmbient ?? X3D_MATERIAL_AMBIENT;
	const direction = worldDirection(light);
	const params = {
		headlight: headlight.visible,
		x: direction.x,
		y: direction.y,
		z: direction.z,
		intensity: light.intensity / Math.PI,
		color: `#${light.color.getHexString()}`,
		ambient: ambient.intensity / (Math.PI * materialAmbient),
	};
	const folder = gui.addFolder(light.name ? `Lights (${light.name})` : 'Lights').close();
	folder.add(params, 'headlight').onChange((on) => (headlight.visible = on));
	const aim = () => setWorldDirection(light, _target.set(params.x, params.y, params.z));
	for (const axis of ['x', 'y', 'z'])
		folder.add(params, axis, -1, 1).name(`direction ${axis}`).onChange(aim);
	folder.add(params, 'intensity', 0, 2).onChange((value) => (light.intensity = value * Math.PI));
	folder.addColor(params, 'color').onChange((value) => light.color.set(value));
	folder
		.add(params, 'ambient', 0, 1)
		.name('ambient intensity')
		.onChange((value) => (ambient.intensity = value * Math.PI * materialAmbient));
	return folder;
}

function addViewerLight(scene, light, name) {
	light.name = name;
	scene.add(light);
	return light;
}

/** Where the light shines, in world space (from the light towards its target). */
function worldDirection(light) {
	light.updateWorldMatrix(true, false);
	light.target.updateWorldMatrix(true, false);
	light.getWorldPosition(_origin);
	light.target.getWorldPosition(_target);
	const direction = _target.sub(_origin);
	return direction.lengthSq() > 0 ? direction.normalize().clone() : new Vector3(0, 0, -1);
}

function setWorldDirection(light, direction) {
	if (direction.lengthSq() === 0) return;
	light.updateWorldMatrix(true, false);
	light.getWorldPosition(_origin);
	const target = light.target;
	target.position.copy(_origin).add(direction);
	if (target.parent) target.parent.worldToLocal(target.position);
	// A target outside the scene graph is not updated by the renderer.
	target.updateMatrixWorld();
}
