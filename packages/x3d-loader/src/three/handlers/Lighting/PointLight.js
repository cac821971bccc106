// PointLight → three.js PointLight at `location`, lighting up to `radius`.
import { PointLight } from 'three';
import PointLightType from '../../../core/nodes/Lighting/PointLight.js';
import { configureLight, finishLights, lightTargets } from './lights.js';

function build(node, context) {
	const light = new PointLight();
	light.position.fromArray(node.fields.location);
	configureLight(light, node, context);
	applyAttenuation(light, node, context);
	return light;
}

/**
 * X3D dims a point or spot light by 1 / max(a + b·d + c·d², 1) and cuts it off
 * at `radius`; three.js by 1 / d^decay with a smooth window (1 − (d/distance)⁴)²
 * that reaches 0 at `distance` (already −12 % at half of it). So distance =
 * radius, and the highest-order term that is set picks decay and scales the
 * intensity: c > 0 → decay 2, intensity / c; else b > 0 → decay 1, intensity / b;
 * else decay 0, intensity / max(a, 1) (constant, the default 1 0 0). Lower-order
 * terms next to a higher one are dropped.
 */
export function applyAttenuation(light, node, context) {
	const { attenuation, radius } = node.fields;
	const [a, b, c] = Array.from(attenuation, (value) => Math.max(0, value || 0));
	if (attenuation.some((value) => value < 0))
		context.warn(node, 'attenuation components below 0 are taken as 0', { field: 'attenuation' });
	const { decay, scale } = attenuationToDecay(a, b, c);
	light.decay = decay;
	light.intensity *= scale;
	light.userData.x3d.intensityScale *= scale;
	if (radius > 0) light.distance = radius;
	else {
		// three.js takes distance 0 as "unlimited"; X3D's radius 0 lights nothing.
		context.warn(node, `radius ${radius} lights nothing; the light is off`, { field: 'radius' });
		light.visible = false;
		light.userData.x3d.on = false;
	}
	light.userData.x3d.attenuation = [a, b, c];
	light.userData.x3d.radius = radius;
}

/** The three.js decay and intensity factor standing in for X3D's attenuation a b c. */
function attenuationToDecay(a, b, c) {
	// Subnormal coefficients would make the intensity infinite: 1e-300 is as bright as it gets.
	if (c > 0) return { decay: 2, scale: 1 / Math.max(c, 1e-300) };
	if (b > 0) return { decay: 1, scale: 1 / Math.max(b, 1e-300) };
	return { decay: 0, scale: 1 / Math.max(a, 1) };
}

const { color, intensity, location, radius } = lightTargets;

export default {
	type: PointLightType,
	build,
	afterBuild: finishLights,
	targets: { color, intensity, location, radius },
};
