// Shape: its geometry's parts (one, or several for BinaryGeometry's primType
// lists) drawn with the material of its Appearance.
import { Group, LineSegments, Mesh, Points } from 'three';
import ShapeType from '../../../core/nodes/Shape/Shape.js';
import { shapeMaterial } from '../../materials.js';

async function build(node, context) {
	const geometryNode = node.fields.geometry;
	if (!geometryNode) return null; // valid X3D: nothing to draw
	const parts = await context.geometry(geometryNode);
	if (!parts) return null;
	const appearance = node.fields.appearance;
	const objects = await Promise.all(
		parts.map(async (part) => drawable(part, await shapeMaterial(appearance, part, context), node)),
	);
	if (objects.length === 1) {
		objects[0].visible = node.fields.visible !== false;
		return objects[0];
	}
	const group = new Group();
	group.visible = node.fields.visible !== false;
	for (const object of objects) group.add(object);
	return group;
}

function drawable(part, material, node, back = material.userData.backMaterial) {
	if (back && part.primitive === 'triangles') {
		// Separate back faces (TwoSidedMaterial, Appearance.backMaterial): the geometry drawn
		// twice, front faces with the material, back faces with its back material.
		const pair = new Group();
		pair.add(drawable(part, material, node, null), drawable(part, back, node, null));
		return pair;
	}
	const object =
		part.primitive === 'points'
			? new Points(part.geometry, material)
			: part.primitive === 'lines'
				? new LineSegments(part.geometry, material)
				: new Mesh(part.geometry, material);
	if (part.matrix) object.applyMatrix4(part.matrix);
	if (part.primitive === 'triangles') {
		object.castShadow = node.fields.castShadow;
		object.receiveShadow = true;
	}
	return object;
}

export default { type: ShapeType, build };
