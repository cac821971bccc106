// TimeSensor (Time component): A clock: fraction_changed runs 0→1 over cycleInterval.
import { defineNode } from '../../node.js';

export default /* @__PURE__ */ defineNode('TimeSensor', {
	component: 'Time',
	containerField: 'children',
	fields: {
		cycleInterval: ['SFTime', 1, '(0,∞)'],
		description: ['SFString', ''],
		enabled: ['SFBool', true],
		loop: ['SFBool', false],
		pauseTime: ['SFTime', 0],
		resumeTime: ['SFTime', 0],
		startTime: ['SFTime', 0],
		stopTime: ['SFTime', 0],
	},
});
