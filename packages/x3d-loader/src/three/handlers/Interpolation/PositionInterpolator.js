// PositionInterpolator: SFVec3f key values, interpolated linearly (a VectorKeyframeTrack).
import PositionInterpolatorType from '../../../core/nodes/Interpolation/PositionInterpolator.js';
import { buildNothing, readKeyframes } from './keyframes.js';

export default {
	type: PositionInterpolatorType,
	build: buildNothing,
	valueType: 'SFVec3f',
	keyframes: (node, context) => readKeyframes(node, context, 3),
};
