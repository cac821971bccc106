// PositionInterpolator2D: SFVec2f key values, interpolated linearly.
import PositionInterpolator2DType from '../../../core/nodes/Interpolation/PositionInterpolator2D.js';
import { buildNothing, readKeyframes } from './keyframes.js';

export default {
	type: PositionInterpolator2DType,
	build: buildNothing,
	valueType: 'SFVec2f',
	keyframes: (node, context) => readKeyframes(node, context, 2),
};
