import { Group } from 'three';

/** Group, StaticGroup, and grouping nodes built as plain groups (Anchor, Billboard, Collision). */
export async function buildGroup(node, context) {
	const group = new Group();
	group.visible = node.fields.visible !== false;
	await context.addChildren(group, node.nodes('children'));
	return group;
}
