// Keys and key values of X3D interpolators, checked once: keys are fractions of
// the TimeSensor's cycle, finite and non-decreasing, one key value (of `width`
// numbers) per key.

/**
 * @param {import('../../../core/node.js').X3DNode} node  an interpolator
 * @param {import('../../BuildContext.js').BuildContext} context
 * @param {number} width  numbers per key value
 * @param {ArrayLike<number> & { subarray: Function }} [keyValue]  the key values, if not the node's own
 * @returns {{ keys: Float64Array, values: Float32Array, width: number, discrete: boolean } | null}
 *   null after a warning; discrete for X3DOM's interpolation="STEP"
 */
export function readKeyframes(node, context, width, keyValue = node.fields.keyValue) {
	const key = node.fields.key;
	const mode = String(node.fields.interpolation ?? 'LINEAR').toUpperCase();
	if (mode === 'CUBICSPLINE') keyValue = splineValues(node, context, key, keyValue, width);
	else if (mode !== 'LINEAR' && mode !== 'STEP') {
		context.warn(node, `unknown interpolation "${node.fields.interpolation}"; LINEAR used`, {
			field: 'interpolation',
		});
	}
	const valueCount = Math.floor(keyValue.length / width);
	const rest = keyValue.length - valueCount * width;
	if (key.length === 0 || valueCount === 0) {
		context.warn(node, `needs key and keyValue; not animated`, {
			field: key.length ? 'keyValue' : 'key',
		});
		return null;
	}
	let count = key.length;
	if (valueCount !== count || rest !== 0) {
		count = Math.min(count, valueCount);
		const leftOver = rest ? ` (and ${rest} numbers more)` : '';
		context.warn(
			node,
			`${key.length} keys and ${valueCount} key values${leftOver}; the first ${count} of each are used`,
			{ field: 'keyValue' },
		);
	}
	let order = Array.from({ length: count }, (_, i) => i).filter((i) => Number.isFinite(key[i]));
	if (order.length < count)
		context.warn(node, `${count - order.length} keys are not numbers; left out`, { field: 'key' });
	if (order.some((index, i) => i > 0 && key[index] < key[order[i - 1]])) {
		context.warn(node, 'keys must not decrease; sorted (with their key values)', { field: 'key' });
		order = order.slice().sort((a, b) => key[a] - key[b] || a - b);
	}
	if (order.length === 0) return null;
	const keys = new Float64Array(order.length);
	const values = new Float32Array(order.length * width);
	order.forEach((index, i) => {
		keys[i] = key[index];
		values.set(keyValue.subarray(index * width, (index + 1) * width), i * width);
	});
	return { keys, values, width, discrete: mode === 'STEP' };
}

/**
 * X3DOM's CUBICSPLINE (glTF's): an in-tangent, a value and an out-tangent per
 * key. The values are kept and interpolated linearly; the tangents are not used
 * (a warning says so), since their time scale is not defined for X3D's
 * fractional keys.
 */
function splineValues(node, context, key, keyValue, width) {
	if (keyValue.length !== key.length * 3 * width) {
		context.warn(
			node,
			'CUBICSPLINE needs 3 key values (in-tangent, value, out-tangent) per key; read as LINEAR',
			{ field: 'keyValue' },
		);
		return keyValue;
	}
	context.warn(node, 'CUBICSPLINE: the tangents are not used; linear between the key values', {
		field: 'interpolation',
	});
	const values = new Float32Array(key.length * width);
	for (let i = 0; i < key.length; i++) {
		values.set(keyValue.subarray((3 * i + 1) * width, (3 * i + 2) * width), i * width);
	}
	return values;
}

/** A handler's build for nodes that make no Object3D (interpolators, sensors, bindables). */
export const buildNothing = () => null;
