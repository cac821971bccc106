// Where an interpolator's values go in three.js. Each node's handler declares
// its animatable fields (`targets: { field: (node, context, animation) => channels }`,
// see NodeHandler in types/index.d.ts); bindTarget asks it and makes the
// KeyframeTracks (one per Object3D, named by uuid, which PropertyBinding
// resolves). The handlers import none of this: the helpers below reach them as
// the third argument, so a loader without the animation component (the points
// entry) bundles no animation code.
import { ColorKeyframeTrack, NumberKeyframeTrack, Quaternion, VectorKeyframeTrack } from 'three';
import { linearColors } from '../color.js';
import { quaternionFromRotation } from '../handlers/Grouping/Transform.js';
import { morphTracks } from './morph.js';
import { objectsOf } from '../scene-graph.js';

/**
 * @typedef {import('../../../types/index.js').AnimationChannel} AnimationChannel
 * @typedef {import('../../../types/index.js').AnimationHelpers} AnimationHelpers
 */

// Value conversions, X3D → three.js, on a key frame list of `width` numbers per key.
const same = (values) => values;
const toLinear = (values) => linearColors(values, 3);
const scaledBy = (factor) => (values) => values.map((value) => value * factor);
const oneMinus = (values) => values.map((value) => 1 - Math.min(1, Math.max(0, value)));

/** Axis-angle rotations to quaternions, each on the same side as the one before (so slerp takes the short way). */
function rotationsToQuaternions(values) {
	const out = new Float32Array(values.length);
	const q = new Quaternion();
	const previous = new Quaternion();
	for (let i = 0; i < values.length; i += 4) {
		quaternionFromRotation(values.subarray(i, i + 4), q);
		if (i > 0 && q.dot(previous) < 0) q.set(-q.x, -q.y, -q.z, -q.w);
		q.toArray(out, i);
		previous.copy(q);
	}
	return out;
}

/**
 * A property of every Object3D built for the node (or of the object `objectFor` picks beside each).
 * @type {AnimationHelpers['objectChannel']}
 */
function objectChannel(node, context, property, Track, { convert = same, objectFor } = {}) {
	const objects = objectsOf(context, node);
	return {
		objects: objectFor ? objects.map((object) => objectFor(object, context, node)) : objects,
		property,
		Track,
		convert,
	};
}

/**
 * Material fields by the three.js material that shows them: lit faces
 * (Phong/Standard, PointPropertiesMaterial) have color and emissive; unlit
 * faces, lines and points show one colour (MeshBasicMaterial's is diffuseColor for
 * a Material drawn unlit, emissiveColor otherwise): the property, the conversion of
 * the values and a step run before the track plays, or null when it has none.
 * @returns {[string, (values: any) => any, ((values: ArrayLike<number>) => void)?] | null}
 */
function materialProperty(material, materialType, field) {
	const lit = 'emissive' in material;
	// Colours in the material's working space (../shading/color-model.js): sRGB as written, or linear.
	const toColor =
		(material.userData.colorSpace ?? material.colorSpace) === 'srgb' ? same : toLinear;
	switch (field) {
		case 'diffuseColor':
		case 'baseColor':
			if (material.vertexColors) return null; // the Color node replaces it (X3D 4, 12.4.4)
			if (lit || (material.isMeshBasicMaterial && materialType === 'Material'))
				return ['color', toColor];
			return null;
		case 'emissiveColor':
			if (lit) return ['emissive', toColor];
			if (material.isMeshBasicMaterial && materialType === 'Material') return null;
			return material.vertexColors ? null : ['color', toColor];
		case 'specularColor':
			return 'specular' in material ? ['specular', toColor] : null;
		case 'transparency':
			return ['opacity', oneMinus, transparentWhenBelowOne(material)];
		case 'shininess':
			if (material.isPointPropertiesMaterial) return ['shininess', same];
			return material.isMeshPhongMaterial ? ['shininess', scaledBy(128)] : null;
		case 'metallic':
			return 'metalness' in material ? ['metalness', same] : null;
		case 'roughness':
			return 'roughness' in material ? ['roughness', same] : null;
		default:
			return null;
	}
}

const transparentWhenBelowOne = (material) => (opacities) => {
	if (opacities.some((opacity) => opacity < 1)) {
		material.transparent = true;
		material.depthWrite = false;
		material.needsUpdate = true;
	}
};

/** An X3D material field on each three.js material made with the node. */
function materialChannels(node, context, field) {
	const channels = [];
	for (const [material, object] of context.drawnWith(node)) {
		const found = materialProperty(material, node.type, field);
		if (!found) continue;
		const [property, convert, prepare] = found;
		channels.push({
			objects: [object],
			property: `material.${property}`,
			Track: material[property]?.isColor ? ColorKeyframeTrack : NumberKeyframeTrack,
			convert,
			prepare,
		});
	}
	return channels;
}

/** A PointPropertiesMaterial uniform named as the PointProperties field. */
function pointMaterialChannels(node, context, field) {
	const Track = field === 'attenuation' ? VectorKeyframeTrack : NumberKeyframeTrack;
	const channels = [];
	for (const [material, object] of context.drawnWith(node)) {
		if (material.isPointPropertiesMaterial)
			channels.push({ objects: [object], property: `material.${field}`, Track, convert: same });
	}
	return channels;
}

/** What every AnimationTarget is handed (its third argument). */
const helpers = Object.freeze({
	objectChannel,
	materialChannels,
	pointMaterialChannels,
	morphTargets: (node, context, field, attribute) => ({
		tracks: (frames, duration, source) =>
			morphTracks(context, node, field, attribute, frames, duration, source),
	}),
	toLinear,
	scaledBy,
	rotationsToQuaternions,
});

/**
 * How to animate `node.field` (field: its declared name), or why it cannot be: the
 * node's handler's `targets[field]`.
 * @returns {{ tracks: (frames: object, duration: number, source: object) => Promise<import('three').KeyframeTrack[]> } | string}
 */
export function bindTarget(context, node, field) {
	const target = context.handlerOf(node)?.targets?.[field];
	if (!target) return `${node.type}.${field} is not animated by this loader`;
	return {
		async tracks(frames, duration, source) {
			const made = target(node, context, helpers, field);
			if ('tracks' in made) return made.tracks(frames, duration, source);
			const times = Array.from(frames.keys, (key) => key * duration);
			const tracks = [];
			for (const channel of [made].flat()) {
				const values = channel.convert ? channel.convert(frames.values) : frames.values;
				channel.prepare?.(values);
				for (const object of channel.objects) {
					if (object)
						tracks.push(new channel.Track(`${object.uuid}.${channel.property}`, times, values));
				}
			}
			return tracks;
		},
	};
}
