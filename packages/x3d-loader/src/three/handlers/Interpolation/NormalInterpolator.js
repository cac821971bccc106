// NormalInterpolator: MFVec3f key values, a whole normal list per key. X3D
// interpolates each normal on the sphere; its morph targets blend linearly and
// three.js normalises, which follows the same great circle at a different pace.
import NormalInterpolatorType from '../../../core/nodes/Interpolation/NormalInterpolator.js';
import { readListKeyframes } from './CoordinateInterpolator.js';
import { buildNothing } from './keyframes.js';

export default {
	type: NormalInterpolatorType,
	build: buildNothing,
	valueType: 'MFVec3f',
	keyframes: readListKeyframes,
};
