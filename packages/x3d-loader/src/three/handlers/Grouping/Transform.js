// Transform: P' = T·C·R·SR·S·−SR·−C·P (19775-1, 10.4.4).
// three.js objects compose T·R·S only, so a Transform with a centre or a scale
// orientation becomes a short chain of groups. The outer group always carries
// the translation; userData.x3d.targets names which object carries rotation and
// scale, for animations routed to them.
import { Group, Quaternion, QuaternionKeyframeTrack, Vector3, VectorKeyframeTrack } from 'three';
import TransformType from '../../../core/nodes/Grouping/Transform.js';
import { correspondingObject } from '../../scene-graph.js';
import { addGroupChildren } from './children.js';

const axis = new Vector3();

export function quaternionFromRotation([x, y, z, angle], target = new Quaternion()) {
	axis.set(x, y, z);
	if (axis.lengthSq() === 0 || !Number.isFinite(angle)) return target.identity();
	return target.setFromAxisAngle(axis.normalize(), angle);
}

async function build(node, context) {
	const { translation, rotation, scale, center, scaleOrientation } = node.fields;
	const outer = new Group();
	outer.visible = node.fields.visible !== false;
	outer.position.fromArray(translation);
	const hasCenter = center[0] !== 0 || center[1] !== 0 || center[2] !== 0;
	const uniformScale = scale[0] === scale[1] && scale[1] === scale[2];
	const hasScaleOrientation = scaleOrientation[3] !== 0 && !uniformScale;
	let inner = outer;
	if (!hasCenter && !hasScaleOrientation) {
		quaternionFromRotation(rotation, outer.quaternion);
		outer.scale.fromArray(scale);
	} else {
		const pivot = new Group(); // C·R
		pivot.position.fromArray(center);
		quaternionFromRotation(rotation, pivot.quaternion);
		const scaled = new Group(); // SR·S
		quaternionFromRotation(scaleOrientation, scaled.quaternion);
		scaled.scale.fromArray(scale);
		const back = new Group(); // −SR·−C = T(−SR⁻¹·C)·SR⁻¹
		back.quaternion.copy(scaled.quaternion).invert();
		back.position.fromArray(center).negate().applyQuaternion(back.quaternion);
		outer.add(pivot);
		pivot.add(scaled);
		scaled.add(back);
		inner = back;
		outer.userData.x3d = { targets: { rotation: pivot.uuid, scale: scaled.uuid } };
	}
	await addGroupChildren(inner, node, context);
	return outer;
}

/** Rotation and scale of a Transform with a centre or scale orientation live on inner groups (see build). */
const innerGroup = (part) => (object, context, node) => {
	const original = context.instancesOf(node)[0];
	const uuid = original?.userData.x3d?.targets?.[part];
	if (!uuid) return object;
	return (
		correspondingObject(original, object, original.getObjectByProperty('uuid', uuid)) ?? object
	);
};

/** @type {Record<string, import('../../../../types/index.js').AnimationTarget>} */
const targets = {
	translation: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'position', VectorKeyframeTrack),
	rotation: (node, context, { objectChannel, rotationsToQuaternions }) =>
		objectChannel(node, context, 'quaternion', QuaternionKeyframeTrack, {
			convert: rotationsToQuaternions,
			objectFor: innerGroup('rotation'),
		}),
	scale: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'scale', VectorKeyframeTrack, { objectFor: innerGroup('scale') }),
};

export default { type: TransformType, build, targets };
