// Grouping component.
import { Group, StaticGroup } from '../../../core/nodes/Grouping/index.js';
import { buildGroup } from './Group.js';
import SwitchHandler from './Switch.js';
import TransformHandler from './Transform.js';

export const groupingHandlers = [
	{ type: Group, build: buildGroup },
	{ type: StaticGroup, build: buildGroup },
	TransformHandler,
	SwitchHandler,
];
