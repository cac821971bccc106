// Where an interpolator's values go in three.js: for an X3D node and field, the
// KeyframeTracks (one per Object3D built for the node, named by uuid, which
// PropertyBinding resolves) and how X3D's values become three.js's.
import {
	ColorKeyframeTrack,
	NumberKeyframeTrack,
	Quaternion,
	QuaternionKeyframeTrack,
	VectorKeyframeTrack,
} from 'three';
import { linearColors } from '../color.js';
import { quaternionFromRotation } from '../handlers/Grouping/Transform.js';
import { targetOf } from '../handlers/Lighting/lights.js';
import { morphTracks } from './morph.js';
import { correspondingObject, documentOrder, objectsOf } from '../scene-graph.js';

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
 * A track target: objects, property path, track type, conversion.
 * @typedef {{ objects: import('three').Object3D[], property: string, Track: typeof import('three').KeyframeTrack, convert: (values: Float32Array) => ArrayLike<number>, prepare?: (values: ArrayLike<number>) => void }} Channel
 */

/**
 * @param {string} property
 * @param {typeof import('three').KeyframeTrack} Track
 * @param {(values: any) => ArrayLike<number>} [convert]
 * @param {(object: import('three').Object3D, context: any, node: any) => import('three').Object3D} [objectFor]
 */
const objectChannel =
	(property, Track, convert = same, objectFor = (object) => object) =>
	(context, node) => ({
		objects: objectsOf(context, node).map((object) => objectFor(object, context, node)),
		property,
		Track,
		convert,
	});

/** Rotation and scale of a Transform with a centre or scale orientation live on inner groups (see Transform.js). */
const transformPart = (part) => (object, context, node) => {
	const original = context.instancesOf(node)[0];
	const uuid = original?.userData.x3d?.targets?.[part];
	if (!uuid) return object;
	return (
		correspondingObject(original, object, original.getObjectByProperty('uuid', uuid)) ?? object
	);
};

const lightIntensity = (context, node) => {
	const objects = objectsOf(context, node);
	const scale = objects[0]?.userData.x3d?.intensityScale ?? Math.PI;
	return { objects, property: 'intensity', Track: NumberKeyframeTrack, convert: scaledBy(scale) };
};

const lightColor = objectChannel('color', ColorKeyframeTrack, toLinear);
const lightDirection = objectChannel('position', VectorKeyframeTrack, same, (light) =>
	targetOf(light),
);
const lightLocation = objectChannel('position', VectorKeyframeTrack);
const lightRadius = objectChannel('distance', NumberKeyframeTrack);
const viewpoint = {
	position: objectChannel('position', VectorKeyframeTrack),
	orientation: objectChannel('quaternion', QuaternionKeyframeTrack, rotationsToQuaternions),
};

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

/** The drawn objects of the Shapes whose Appearance holds `node` in `appearanceField`, one per distinct material. */
function shapeMaterials(context, node, appearanceField) {
	const byMaterial = new Map();
	for (const shape of documentOrder(context).keys()) {
		if (shape.type !== 'Shape' || shape.fields.appearance?.fields?.[appearanceField] !== node)
			continue;
		for (const object of objectsOf(context, shape)) {
			object.traverse((/** @type {import('three').Mesh} */ drawn) => {
				if (drawn.material && !Array.isArray(drawn.material) && !byMaterial.has(drawn.material))
					byMaterial.set(drawn.material, drawn);
			});
		}
	}
	return byMaterial;
}

const materialChannels = (field) => (context, node) => {
	const channels = [];
	for (const [material, object] of shapeMaterials(context, node, 'material')) {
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
};

const pointPropertiesChannel = (property, Track) => (context, node) => {
	const channels = [];
	for (const [material, object] of shapeMaterials(context, node, 'pointProperties')) {
		if (material.isPointPropertiesMaterial)
			channels.push({ objects: [object], property: `material.${property}`, Track, convert: same });
	}
	return channels;
};

const materialTargets = (...fields) =>
	Object.fromEntries(fields.map((field) => [field, materialChannels(field)]));
const phongMaterial = materialTargets(
	'diffuseColor',
	'emissiveColor',
	'specularColor',
	'transparency',
	'shininess',
);

/** node type → field → channel maker. */
const TARGETS = {
	Transform: {
		translation: objectChannel('position', VectorKeyframeTrack),
		rotation: objectChannel(
			'quaternion',
			QuaternionKeyframeTrack,
			rotationsToQuaternions,
			transformPart('rotation'),
		),
		scale: objectChannel('scale', VectorKeyframeTrack, same, transformPart('scale')),
	},
	Viewpoint: viewpoint,
	OrthoViewpoint: viewpoint,
	DirectionalLight: { color: lightColor, intensity: lightIntensity, direction: lightDirection },
	PointLight: {
		color: lightColor,
		intensity: lightIntensity,
		location: lightLocation,
		radius: lightRadius,
	},
	SpotLight: {
		color: lightColor,
		intensity: lightIntensity,
		location: lightLocation,
		direction: lightDirection,
		radius: lightRadius,
		cutOffAngle: objectChannel('angle', NumberKeyframeTrack, (values) =>
			values.map((value) => Math.min(Math.PI / 2, Math.max(0, value))),
		),
	},
	Material: phongMaterial,
	TwoSidedMaterial: phongMaterial,
	UnlitMaterial: materialTargets('emissiveColor', 'transparency'),
	PhysicalMaterial: materialTargets(
		'baseColor',
		'emissiveColor',
		'transparency',
		'metallic',
		'roughness',
	),
	PointProperties: {
		pointSizeScaleFactor: pointPropertiesChannel('pointSizeScaleFactor', NumberKeyframeTrack),
		pointSizeMinValue: pointPropertiesChannel('pointSizeMinValue', NumberKeyframeTrack),
		pointSizeMaxValue: pointPropertiesChannel('pointSizeMaxValue', NumberKeyframeTrack),
		attenuation: pointPropertiesChannel('attenuation', VectorKeyframeTrack),
	},
};

/** Fields animated as morph targets of the geometries that use the node. */
const MORPH_TARGETS = { Coordinate: { point: 'position' }, Normal: { vector: 'normal' } };

/**
 * How to animate `node.field` (field: its declared name), or why it cannot be.
 * @returns {{ tracks: (frames: object, duration: number, source: object) => Promise<import('three').KeyframeTrack[]> } | string}
 */
export function bindTarget(context, node, field) {
	const attribute = MORPH_TARGETS[node.type]?.[field];
	if (attribute)
		return {
			tracks: (frames, duration, source) =>
				morphTracks(context, node, field, attribute, frames, duration, source),
		};
	const make = TARGETS[node.type]?.[field];
	if (!make) return `${node.type}.${field} is not animated by this loader`;
	return {
		async tracks(frames, duration) {
			const times = Array.from(frames.keys, (key) => key * duration);
			const tracks = [];
			for (const channel of [make(context, node)].flat()) {
				const values = channel.convert(frames.values);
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
