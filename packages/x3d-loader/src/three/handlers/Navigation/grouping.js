// Navigation nodes that group children: Billboard and Collision, built as plain groups.
import { Billboard, Collision } from '../../../core/nodes/Navigation/index.js';
import { buildGroup } from '../Grouping/Group.js';

export const navigationGroupHandlers = [
	{
		type: Billboard,
		async build(node, context) {
			context.warn(
				node,
				'Billboard is built as a plain group: its children do not turn to face the viewer',
			);
			return buildGroup(node, context);
		},
	},
	{
		type: Collision,
		async build(node, context) {
			// The proxy is for collision only and is not drawn.
			const group = await buildGroup(node, context);
			group.userData.x3d = { collisionEnabled: node.fields.enabled };
			return group;
		},
	},
];
