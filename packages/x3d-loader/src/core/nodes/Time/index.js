// The Time component's node types.
import TimeSensor from './TimeSensor.js';

export { TimeSensor };
export const timeNodes = [TimeSensor];
