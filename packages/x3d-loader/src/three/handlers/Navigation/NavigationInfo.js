// NavigationInfo: no object; its settings go to the result (`navigationInfo` is
// the first in document order). The loader's attachHeadlight reads `headlight`.
import NavigationInfoType from '../../../core/nodes/Navigation/NavigationInfo.js';
import { isMainScene, sortBindables } from '../../scene-graph.js';

function build(node, context) {
	const f = node.fields;
	context.shared.navigationInfos.push({
		headlight: f.headlight,
		type: Array.from(f.type),
		speed: f.speed,
		avatarSize: Array.from(f.avatarSize),
		visibilityLimit: f.visibilityLimit,
		transitionType: Array.from(f.transitionType),
		transitionTime: f.transitionTime,
		node,
	});
	return null;
}

function afterBuild(context) {
	if (isMainScene(context))
		sortBindables(context, context.shared.navigationInfos, (info) => info.node);
}

export default { type: NavigationInfoType, build, afterBuild };
