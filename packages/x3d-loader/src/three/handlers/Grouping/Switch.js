// Switch: only the child whichChoice is built (−1 or out of range: none).
import { Group } from 'three';
import SwitchType from '../../../core/nodes/Grouping/Switch.js';

async function build(node, context) {
	const group = new Group();
	const children = node.nodes('children');
	const choice = node.fields.whichChoice;
	group.userData.x3d = { whichChoice: choice, choices: children.length };
	if (choice >= 0 && choice < children.length) {
		const chosen = await context.object(children[choice]);
		if (chosen) group.add(chosen);
	} else if (choice >= children.length && children.length > 0) {
		context.warn(
			node,
			`whichChoice ${choice} but only ${children.length} children; nothing shown`,
			{ field: 'whichChoice' },
		);
	}
	return group;
}

export default { type: SwitchType, build };
