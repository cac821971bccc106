// LOD → X3DLOD (../../X3DLOD.js): every level is built at load, whether or not a
// camera ever comes near it (in Node, with no camera, too); the renderer shows one
// per frame. Inlines inside levels are fetched at load as well.
import { Group } from 'three';
import LODType from '../../../core/nodes/Navigation/LOD.js';
import { X3DLOD } from '../../X3DLOD.js';

async function build(node, context) {
	const lod = new X3DLOD();
	lod.visible = node.fields.visible !== false;
	lod.center.fromArray(node.fields.center);
	lod.forceTransitions = node.fields.forceTransitions;
	let ranges = Array.from(node.fields.range);
	if (ranges.some((r, i) => !(r >= 0) || (i > 0 && r < ranges[i - 1]))) {
		context.warn(
			node,
			`range ${ranges.join(' ')} is not increasing and ≥ 0; sorted, without the rest`,
			{
				field: 'range',
			},
		);
		ranges = ranges.filter((r) => r >= 0).sort((a, b) => a - b);
	}
	const children = node.nodes('children');
	if (ranges.length && children.length > ranges.length + 1)
		context.warn(
			node,
			`${children.length} levels for ${ranges.length} ranges: levels past ${ranges.length + 1} are never shown`,
			{ field: 'range' },
		);
	// A child that builds nothing (an empty Group is still an object) keeps its level as an empty Group.
	const objects = await Promise.all(children.map((child) => context.object(child)));
	lod.setLevels(
		objects.map((object) => object ?? new Group()),
		ranges,
	);
	lod.userData.x3d = { center: [...node.fields.center], range: ranges };
	return lod;
}

export default { type: LODType, build };
