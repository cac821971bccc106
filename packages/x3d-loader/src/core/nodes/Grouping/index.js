// The Grouping component's node types.
import Group from './Group.js';
import Transform from './Transform.js';
import Switch from './Switch.js';
import StaticGroup from './StaticGroup.js';

export { Group, Transform, Switch, StaticGroup };
export const groupingNodes = [Group, Transform, Switch, StaticGroup];
