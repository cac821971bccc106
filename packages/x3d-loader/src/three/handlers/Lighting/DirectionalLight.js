// DirectionalLight → three.js DirectionalLight at the node's place in the scene
// graph, its target a child at `direction`, so parent transforms turn the light.
import { DirectionalLight } from 'three';
import DirectionalLightType from '../../../core/nodes/Lighting/DirectionalLight.js';
import { attachTarget, configureLight, finishLights, lightTargets } from './lights.js';

function build(node, context) {
	const light = new DirectionalLight();
	light.position.set(0, 0, 0);
	attachTarget(light, node.fields.direction, node, context);
	configureLight(light, node, context);
	return light;
}

const { color, intensity, direction } = lightTargets;

export default {
	type: DirectionalLightType,
	build,
	afterBuild: finishLights,
	targets: { color, intensity, direction },
};
