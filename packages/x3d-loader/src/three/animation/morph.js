// CoordinateInterpolator → Coordinate.point and NormalInterpolator →
// Normal.vector: morph targets on the geometries built from the node, one per
// key. The geometry handler rebuilds each geometry with the key's list in place
// of the node's own (so whatever it does to the list — triangulation, flattening
// per corner, generated normals — happens to the key's list too), and each drawn
// object gets, per key i, a track of morphTargetInfluences[i] that rises from 0
// at key i − 1 to 1 at key i and falls to 0 at key i + 1 (a hat: linear in the
// number of keys, where one track of every influence at every key would hold
// keys² numbers): absolute targets (morphTargetsRelative false) whose weights
// sum to 1 blend exactly as X3D's linear interpolation.
import { Box3, NumberKeyframeTrack, Sphere } from 'three';
import { Diagnostics } from '../../core/diagnostics.js';
import { documentOrder, objectsOf } from '../scene-graph.js';

/**
 * @param {import('../BuildContext.js').BuildContext} context
 * @param {import('../../core/node.js').X3DNode} node  Coordinate or Normal
 * @param {string} field  point or vector
 * @param {'position' | 'normal'} attribute
 * @param {{ keys: Float64Array, values: Float32Array, width: number }} frames
 * @param {number} duration
 * @param {{ interpolator: import('../../core/node.js').X3DNode, warn: (message: string) => void }} source
 */
export async function morphTracks(context, node, field, attribute, frames, duration, source) {
	const tracks = [];
	const times = Array.from(frames.keys, (key) => key * duration);
	const owners = context.memo('x3d:morphOwners', () => new Map());
	for (const { geometryNode, geometryField, shapes } of usersOf(context, node)) {
		const parts = await context.geometry(geometryNode);
		if (!parts) continue;
		const owner = owners.get(geometryNode);
		if (owner && owner !== source.interpolator) {
			source.warn(
				`${geometryNode.label} is already morphed by ${owner.label}; one list interpolator per geometry`,
			);
			continue;
		}
		if (!owner) {
			const targets = await keyGeometries(
				context,
				geometryNode,
				geometryField,
				node,
				field,
				frames,
			);
			const problem = applyTargets(parts, targets, attribute);
			if (problem) {
				source.warn(`${geometryNode.label}: ${problem}; not animated`);
				continue;
			}
			owners.set(geometryNode, source.interpolator);
		}
		const geometries = new Set(parts.map((part) => part.geometry));
		for (const shape of shapes) {
			for (const object of objectsOf(context, shape)) {
				object.traverse((/** @type {import('three').Mesh} */ drawn) => {
					if (!geometries.has(drawn.geometry)) return;
					drawn.updateMorphTargets();
					tracks.push(...hatTracks(drawn, times));
				});
			}
		}
	}
	return tracks;
}

/** Per key, the influence of its target: 0 at the keys around it, 1 at its own. */
function hatTracks(drawn, times) {
	const last = times.length - 1;
	return times.map((time, i) => {
		const at = [time];
		const values = [1];
		if (i > 0) (at.unshift(times[i - 1]), values.unshift(0));
		if (i < last) (at.push(times[i + 1]), values.push(0));
		return new NumberKeyframeTrack(`${drawn.uuid}.morphTargetInfluences[${i}]`, at, values);
	});
}

/** Geometry nodes that hold `node` in one of their fields, with the Shapes that draw them. */
function usersOf(context, node) {
	const users = [];
	const nodes = [...documentOrder(context).keys()];
	for (const geometryNode of nodes) {
		if (!context.handlerOf(geometryNode)?.geometry) continue;
		const geometryField = [...geometryNode.nodeType.fields.keys()].find(
			(name) => geometryNode.fields[name] === node,
		);
		if (!geometryField) continue;
		const shapes = nodes.filter(
			(shape) => shape.type === 'Shape' && shape.fields.geometry === geometryNode,
		);
		users.push({ geometryNode, geometryField, shapes });
	}
	return users;
}

/** The geometry parts built with each key's list in place of `node.field`. */
async function keyGeometries(context, geometryNode, geometryField, node, field, frames) {
	const handler = context.handlerOf(geometryNode);
	const targets = [];
	for (let i = 0; i < frames.keys.length; i++) {
		const list = frames.values.subarray(i * frames.width, (i + 1) * frames.width);
		const copy = withField(geometryNode, geometryField, withField(node, field, list));
		const built = await quietly(context, () => handler.geometry(copy, context));
		targets.push(built ? [built].flat() : null);
	}
	return targets;
}

/** Puts the keys' attributes on the parts as morph targets; returns what went wrong, if anything. */
function applyTargets(parts, targets, attribute) {
	for (let k = 0; k < targets.length; k++) {
		if (!targets[k] || targets[k].length !== parts.length) return `key ${k} does not build`;
		for (let p = 0; p < parts.length; p++) {
			const expected = parts[p].geometry.attributes[attribute]?.count;
			const got = targets[k][p].geometry.attributes[attribute]?.count;
			if (expected === undefined) return `it has no ${attribute}s to morph`;
			if (got !== expected) return `key ${k} gives ${got} ${attribute}s for ${expected}`;
		}
	}
	for (let p = 0; p < parts.length; p++) {
		const geometry = parts[p].geometry;
		geometry.morphAttributes[attribute] = targets.map(
			(parts) => parts[p].geometry.attributes[attribute],
		);
		geometry.morphTargetsRelative = false;
		if (attribute === 'position') growBounds(geometry);
	}
	return null;
}

/** Bounds that hold every key's shape, so frustum culling keeps the morphed object. */
function growBounds(geometry) {
	const box = geometry.boundingBox?.clone() ?? new Box3();
	const targetBox = new Box3();
	for (const target of geometry.morphAttributes.position) {
		targetBox.setFromBufferAttribute(target);
		const corners = [...targetBox.min.toArray(), ...targetBox.max.toArray()];
		if (corners.every(Number.isFinite)) box.union(targetBox);
	}
	if (box.isEmpty()) return;
	geometry.boundingBox = box;
	geometry.boundingSphere = box.getBoundingSphere(new Sphere());
}

/** A copy of an X3D node with one field replaced (own fields, defaults and `has` as the original). */
function withField(node, field, value) {
	const copy = Object.assign(Object.create(Object.getPrototypeOf(node)), node);
	copy.fields = Object.assign(Object.create(Object.getPrototypeOf(node.fields)), node.fields, {
		[field]: value,
	});
	return copy;
}

/** Runs a rebuild without repeating the warnings the first build gave. */
async function quietly(context, run) {
	const diagnostics = context.diagnostics;
	context.diagnostics = new Diagnostics();
	try {
		return await run();
	} catch {
		return null;
	} finally {
		context.diagnostics = diagnostics;
	}
}
