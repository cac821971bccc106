// The children of a grouping node, or, for a Transform or Group that carries
// x3d-pack's MetadataSet (a point octree, docs/point-octree.md), a streaming
// point cloud in their place (loader option pointOctrees: 'stream', the
// default; 'static' builds the plain scene graph). The streaming code is
// loaded only by scenes that have such a cloud.
import { metadataSet, PACK_SET } from '../../octree/format.js';

export async function addGroupChildren(group, node, context) {
	if (context.options.pointOctrees !== 'static' && metadataSet(node, PACK_SET)) {
		const { buildStreamingCloud } = await import('../../octree/build.js');
		const cloud = await buildStreamingCloud(node, context);
		if (cloud) {
			group.add(cloud);
			return group;
		}
	}
	return context.addChildren(group, node.nodes('children'));
}
