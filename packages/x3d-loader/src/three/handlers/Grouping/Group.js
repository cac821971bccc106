import { Group } from 'three';
import { addGroupChildren } from './children.js';

/** Group, StaticGroup, and grouping nodes built as plain groups (Anchor, Billboard, Collision). */
export async function buildGroup(node, context) {
	const group = new Group();
	group.visible = node.fields.visible !== false;
	await addGroupChildren(group, node, context);
	return group;
}
