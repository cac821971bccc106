// What a load result must hold, whatever the input: finite numbers in every
// matrix, bound, attribute, camera projection (also after applyViewpointAspect)
// and animation track, also after the animations have run (mixer.update).
// Used by the hostile-scene tests and by the fuzz script.
import { AnimationMixer } from 'three';
import { applyViewpointAspect, playX3DAnimations } from '../../src/index.js';

/**
 * Every non-finite number reachable from a result, as `where: value` strings
 * (at most `limit`); an empty array when everything is finite.
 * @param {import('@pointprops/x3d-loader').X3DResult} result
 */
export function findNonFinite(result, { limit = 20 } = {}) {
	const problems = [];
	const report = (where, value) => {
		if (problems.length < limit) problems.push(`${where}: ${value}`);
	};
	const numbers = (where, values) => {
		if (!values) return;
		for (let i = 0; i < values.length; i++) {
			if (!Number.isFinite(values[i])) {
				report(`${where}[${i}]`, values[i]);
				return;
			}
		}
	};
	const scalar = (where, value) => {
		if (typeof value === 'number' && !Number.isFinite(value)) report(where, value);
	};
	const { scene } = result;
	const objects = (label) => {
		scene.updateMatrixWorld(true);
		scene.traverse((object) => {
			const name = `${label}${object.type} "${object.name}"`;
			numbers(`${name}.matrix`, object.matrix.elements);
			numbers(`${name}.matrixWorld`, object.matrixWorld.elements);
			if (object.morphTargetInfluences)
				numbers(`${name}.morphTargetInfluences`, object.morphTargetInfluences);
			if (object.isLight) {
				scalar(`${name}.intensity`, object.intensity);
				scalar(`${name}.distance`, object.distance);
				scalar(`${name}.decay`, object.decay);
				scalar(`${name}.angle`, object.angle);
				scalar(`${name}.penumbra`, object.penumbra);
				if (object.target) numbers(`${name}.target`, object.target.matrixWorld.elements);
			}
		});
	};
	objects('');
	const geometries = new Set();
	const materials = new Set();
	scene.traverse((object) => {
		if (object.geometry) geometries.add(object.geometry);
		for (const material of [object.material].flat()) if (material) materials.add(material);
	});
	for (const geometry of geometries) {
		const name = `geometry ${geometry.userData.x3d?.type ?? ''}`;
		if (!geometry.boundingBox) geometry.computeBoundingBox();
		if (!geometry.boundingSphere) geometry.computeBoundingSphere();
		const box = geometry.boundingBox;
		if (box && !box.isEmpty())
			numbers(`${name}.boundingBox`, [...box.min.toArray(), ...box.max.toArray()]);
		const sphere = geometry.boundingSphere;
		if (sphere && sphere.radius >= 0)
			numbers(`${name}.boundingSphere`, [...sphere.center.toArray(), sphere.radius]);
		for (const [attribute, buffer] of Object.entries(geometry.attributes)) {
			const array = buffer.isInterleavedBufferAttribute ? buffer.data.array : buffer.array;
			numbers(`${name}.attributes.${attribute}`, array);
		}
		for (const [attribute, targets] of Object.entries(geometry.morphAttributes))
			targets.forEach((target, i) =>
				numbers(`${name}.morphAttributes.${attribute}[${i}]`, target.array),
			);
		if (geometry.index) numbers(`${name}.index`, geometry.index.array);
		// drawRange.count Infinity is three.js's "everything".
		const { start, count } = geometry.drawRange;
		numbers(`${name}.drawRange`, [start, count === Infinity ? 0 : count]);
		for (const group of geometry.groups)
			numbers(`${name}.groups`, [group.start, group.count, group.materialIndex ?? 0]);
	}
	for (const material of materials) {
		const name = `material ${material.type}`;
		for (const key of [
			'opacity',
			'size',
			'shininess',
			'roughness',
			'metalness',
			'emissiveIntensity',
		])
			scalar(`${name}.${key}`, material[key]);
		for (const key of ['color', 'emissive', 'specular'])
			if (material[key]?.isColor) numbers(`${name}.${key}`, material[key].toArray());
		for (const [uniform, { value }] of Object.entries(material.uniforms ?? {})) {
			if (typeof value === 'number') scalar(`${name}.uniforms.${uniform}`, value);
			else if (value?.toArray && !value.isTexture)
				numbers(`${name}.uniforms.${uniform}`, value.toArray());
		}
	}
	for (const camera of result.cameras) {
		const name = `camera ${camera.type} "${camera.name}"`;
		numbers(`${name}.projectionMatrix`, camera.projectionMatrix.elements);
		for (const aspect of [1, 16 / 9, 9 / 16, 1e-6, 1e6, 0, NaN]) {
			applyViewpointAspect(camera, aspect);
			numbers(`${name}.projectionMatrix after applyViewpointAspect(${aspect})`, [
				...camera.projectionMatrix.elements,
				...camera.projectionMatrixInverse.elements,
			]);
		}
	}
	for (const clip of result.animations) {
		scalar(`clip "${clip.name}".duration`, clip.duration);
		for (const track of clip.tracks) {
			numbers(`track ${track.name}.times`, track.times);
			numbers(`track ${track.name}.values`, track.values);
		}
	}
	if (result.animations.length) {
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, result);
		for (const step of [0, 0.013, 0.25, 1, 7.5, 1000]) {
			mixer.update(step);
			objects(`after mixer.update(${step}): `);
		}
	}
	const fog = result.fog;
	if (fog) for (const key of ['near', 'far', 'density']) scalar(`fog.${key}`, fog[key]);
	if (result.background?.color?.isColor)
		numbers('background.color', result.background.color.toArray());
	return problems;
}
