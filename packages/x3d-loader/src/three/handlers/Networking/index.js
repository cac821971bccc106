// Networking component: Inline, and Anchor as a group that remembers its link.
import { Anchor } from '../../../core/nodes/Networking/index.js';
import { buildGroup } from '../Grouping/Group.js';
import InlineHandler from './Inline.js';

const AnchorHandler = {
	type: Anchor,
	async build(node, context) {
		const group = await buildGroup(node, context);
		group.userData.x3d = {
			url: Array.from(node.fields.url),
			description: node.fields.description,
			parameter: Array.from(node.fields.parameter),
		};
		return group;
	},
};

export const networkingHandlers = [InlineHandler, AnchorHandler];
