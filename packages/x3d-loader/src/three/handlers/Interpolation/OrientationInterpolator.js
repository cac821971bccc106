// OrientationInterpolator: axis-angle key values, interpolated spherically along the shorter arc (a QuaternionKeyframeTrack).
import OrientationInterpolatorType from '../../../core/nodes/Interpolation/OrientationInterpolator.js';
import { buildNothing, readKeyframes } from './keyframes.js';

export default {
	type: OrientationInterpolatorType,
	build: buildNothing,
	valueType: 'SFRotation',
	keyframes: (node, context) => readKeyframes(node, context, 4),
};
