// Time and Interpolation components: TimeSensor, the interpolators, and the ROUTE
// pass that makes AnimationClips of them.
import { interpolatorHandlers } from '../Interpolation/index.js';
import TimeSensorHandler from './TimeSensor.js';

export const animationHandlers = [TimeSensorHandler, ...interpolatorHandlers];
