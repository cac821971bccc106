// ScalarInterpolator: SFFloat key values, interpolated linearly (a NumberKeyframeTrack).
import ScalarInterpolatorType from '../../../core/nodes/Interpolation/ScalarInterpolator.js';
import { buildNothing, readKeyframes } from './keyframes.js';

export default {
	type: ScalarInterpolatorType,
	build: buildNothing,
	valueType: 'SFFloat',
	keyframes: (node, context) => readKeyframes(node, context, 1),
};
