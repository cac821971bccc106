// CoordinateInterpolator: MFVec3f key values, a whole coordinate list per key,
// interpolated linearly point by point (morph targets on the geometry of the
// Coordinate's users; see ../../animation/morph.js).
import CoordinateInterpolatorType from '../../../core/nodes/Interpolation/CoordinateInterpolator.js';
import { buildNothing, readKeyframes } from './keyframes.js';

/** Key frames of interpolators whose key values are lists of the same length per key. */
export function readListKeyframes(node, context) {
	const { key, keyValue } = node.fields;
	const perKey = key.length ? Math.floor(keyValue.length / 3 / key.length) : 0;
	if (key.length && keyValue.length !== perKey * 3 * key.length) {
		context.warn(
			node,
			`${keyValue.length / 3} key values are not the same number for each of the ${key.length} keys; ${perKey} per key used`,
			{ field: 'keyValue' },
		);
	}
	if (perKey === 0) return readKeyframes(node, context, 3, keyValue.subarray(0, 0));
	return readKeyframes(node, context, perKey * 3, keyValue.subarray(0, perKey * 3 * key.length));
}

export default {
	type: CoordinateInterpolatorType,
	build: buildNothing,
	valueType: 'MFVec3f',
	keyframes: readListKeyframes,
};
