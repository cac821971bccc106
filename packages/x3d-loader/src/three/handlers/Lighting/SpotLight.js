// SpotLight → three.js SpotLight at `location`, its target a child at `direction`.
// The cone: angle = cutOffAngle; X3D is at full intensity inside beamWidth and
// falls to 0 at cutOffAngle, three.js fades over the outer `penumbra` fraction of
// the angle: penumbra = (cutOffAngle − beamWidth) / cutOffAngle, in [0, 1].
import { NumberKeyframeTrack, SpotLight } from 'three';
import SpotLightType from '../../../core/nodes/Lighting/SpotLight.js';
import { attachTarget, configureLight, finishLights, lightTargets } from './lights.js';
import { applyAttenuation } from './PointLight.js';

function build(node, context) {
	const light = new SpotLight();
	light.position.fromArray(node.fields.location);
	attachTarget(light, node.fields.direction, node, context);
	configureLight(light, node, context);
	applyAttenuation(light, node, context);
	const { cutOffAngle, beamWidth } = node.fields;
	let angle = cutOffAngle;
	if (!(angle > 0 && angle <= Math.PI / 2)) {
		angle = Math.PI / 2; // the widest three.js cone, and X3D 4's default
		context.warn(node, `cutOffAngle ${cutOffAngle} is outside (0, π/2]; π/2 used`, {
			field: 'cutOffAngle',
		});
	}
	light.angle = angle;
	light.penumbra = spotPenumbra(angle, beamWidth);
	// X3D's own cone, for X3D-lit materials (linear in the angle; ../../shading/).
	light.userData.x3d.cutOffAngle = angle;
	light.userData.x3d.beamWidth = Math.min(Math.max(beamWidth, 0), angle);
	return light;
}

/** three.js's penumbra for X3D's beamWidth inside a cone of `angle` (beamWidth ≥ angle: a hard edge). */
function spotPenumbra(angle, beamWidth) {
	return Math.min(1, Math.max(0, (angle - beamWidth) / angle));
}

const { color, intensity, location, direction, radius } = lightTargets;
/** @type {import('../../../../types/index.js').AnimationTarget} */
const cutOffAngle = (node, context, { objectChannel }) =>
	objectChannel(node, context, 'angle', NumberKeyframeTrack, {
		convert: (values) => values.map((value) => Math.min(Math.PI / 2, Math.max(0, value))),
	});

export default {
	type: SpotLightType,
	build,
	afterBuild: finishLights,
	targets: { color, intensity, location, direction, radius, cutOffAngle },
};
