// The lights X3D-lit materials see: once per frame (per renderer, scene and
// camera), the scene's visible directional, point and spot lights become X3D
// light parameters in eye space, in uniforms every such material shares. X3D's
// own lights carry their X3D values in userData.x3d (intensity before three.js's
// π, attenuation, radius, beamWidth, cutOffAngle, ambientIntensity); any other
// three.js light (the headlight, an app's own) is read as X3D would mean it:
// intensity / π, no ambient term, decay 0 / 1 / 2 as attenuation 1 0 0 / 0 1 0 /
// 0 0 1, distance as radius, the cone's angle and penumbra as cutOffAngle and
// beamWidth. The loader's AmbientLight stand-in (userData.x3d.ambientFor) is left
// out: here every light has its own ambient term.
import { Color, Matrix3, Matrix4, SRGBColorSpace, Vector3 } from 'three';
import { X3D_MAX_LIGHTS } from './x3d_lighting.glsl.js';

const DIRECTIONAL = 0;
const POINT = 1;
const SPOT = 2;
/** A radius no distance reaches (the largest float32, for three.js lights with distance 0). */
const UNBOUNDED = 3.4e38;

function lightUniform() {
	return {
		color: new Vector3(),
		ambient: new Vector3(),
		position: new Vector3(),
		direction: new Vector3(0, 0, -1),
		attenuation: new Vector3(1, 0, 0),
		toLocal: new Matrix3(),
		radius: 0,
		beamWidth: 0,
		cutOffAngle: 0,
		type: DIRECTIONAL,
	};
}

/** Uniforms shared by every material lit in `space` ('srgb' | 'linear'). */
function createState() {
	return {
		uniforms: {
			x3dLights: { value: Array.from({ length: X3D_MAX_LIGHTS }, lightUniform) },
			x3dLightCount: { value: 0 },
		},
		frame: -1,
		renderer: null,
		scene: null,
		camera: null,
		view: new Matrix4(),
		warned: false,
	};
}

const states = { srgb: createState(), linear: createState() };

/** The shared light uniforms of a working space (insert them into a material's uniforms). */
export const x3dLightUniforms = (space) => states[space].uniforms;

const _color = /*@__PURE__*/ new Color();
const _matrix = /*@__PURE__*/ new Matrix4();
const _position = /*@__PURE__*/ new Vector3();
const _target = /*@__PURE__*/ new Vector3();

/** Refreshes the uniforms of `space` for this frame; cheap when already done. */
export function updateX3DLights(space, renderer, scene, camera) {
	const state = states[space];
	const frame = renderer.info.render.frame;
	if (
		state.frame === frame &&
		state.renderer === renderer &&
		state.scene === scene &&
		state.camera === camera &&
		state.view.equals(camera.matrixWorldInverse)
	)
		return;
	Object.assign(state, { frame, renderer, scene, camera });
	state.view.copy(camera.matrixWorldInverse);
	const lights = [];
	scene.traverseVisible((object) => {
		if (
			(object.isDirectionalLight || object.isPointLight || object.isSpotLight) &&
			!object.userData.x3d?.ambientFor &&
			object.layers.test(camera.layers)
		)
			lights.push(object);
	});
	if (lights.length > X3D_MAX_LIGHTS && !state.warned) {
		state.warned = true;
		console.warn(
			`THREE.X3DLoader: ${lights.length} lights; X3D materials are lit by the first ${X3D_MAX_LIGHTS}`,
		);
	}
	const count = Math.min(lights.length, X3D_MAX_LIGHTS);
	const uniforms = state.uniforms.x3dLights.value;
	for (let i = 0; i < count; i++)
		fillLight(uniforms[i], lights[i], space, camera.matrixWorldInverse);
	state.uniforms.x3dLightCount.value = count;
}

function fillLight(uniform, light, space, view) {
	const x3d = light.userData.x3d?.intensityScale ? light.userData.x3d : null;
	const intensity = x3d ? light.intensity / x3d.intensityScale : light.intensity / Math.PI;
	light.color.getRGB(_color, space === 'srgb' ? SRGBColorSpace : undefined);
	uniform.color.set(_color.r, _color.g, _color.b).multiplyScalar(intensity);
	uniform.ambient.set(_color.r, _color.g, _color.b).multiplyScalar(x3d?.ambientIntensity ?? 0);
	_matrix.multiplyMatrices(view, light.matrixWorld);
	uniform.position.setFromMatrixPosition(_matrix);
	if (light.isDirectionalLight || light.isSpotLight) {
		_position.setFromMatrixPosition(light.matrixWorld);
		_target.setFromMatrixPosition(light.target.matrixWorld);
		uniform.direction.subVectors(_target, _position).transformDirection(view);
	}
	if (light.isDirectionalLight) {
		uniform.type = DIRECTIONAL;
		return;
	}
	uniform.type = light.isSpotLight ? SPOT : POINT;
	uniform.toLocal.setFromMatrix4(_matrix).invert();
	if (x3d) {
		uniform.attenuation.fromArray(x3d.attenuation);
		uniform.radius = x3d.radius;
	} else {
		const decay = Math.round(light.decay);
		uniform.attenuation.set(decay === 0 ? 1 : 0, decay === 1 ? 1 : 0, decay >= 2 ? 1 : 0);
		uniform.radius = light.distance > 0 ? light.distance : UNBOUNDED;
	}
	if (light.isSpotLight) {
		uniform.cutOffAngle = x3d?.cutOffAngle ?? light.angle;
		uniform.beamWidth = x3d?.beamWidth ?? light.angle * (1 - light.penumbra);
	}
}
