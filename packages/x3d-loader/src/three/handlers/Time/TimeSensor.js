// TimeSensor: no object; the clock of an AnimationClip. The scene's ROUTEs become
// clips in the pass after the build (../../animation/routes.js).
import TimeSensorType from '../../../core/nodes/Time/TimeSensor.js';
import { buildAnimations } from '../../animation/routes.js';
import { buildNothing } from '../Interpolation/keyframes.js';

export default { type: TimeSensorType, build: buildNothing, afterBuild: buildAnimations };
