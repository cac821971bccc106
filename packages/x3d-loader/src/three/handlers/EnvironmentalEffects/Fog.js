// Fog → three.js Fog (LINEAR) or FogExp2 (EXPONENTIAL), in the result's fog list
// (`context.shared.fogs`, document order; X3D binds the first). three.js fogs by
// view depth, X3D by distance from the viewer: they agree on the view axis.
import { Fog, FogExp2 } from 'three';
import FogType from '../../../core/nodes/EnvironmentalEffects/Fog.js';
import { colorFromX3D } from '../../color.js';
import { isMainScene, sortBindables } from '../../scene-graph.js';

/** What EXPONENTIAL fog leaves visible at visibilityRange (X3D: 0; one 8-bit step here). */
const EXPONENTIAL_VISIBILITY_AT_RANGE = 1 / 256;

function build(node, context) {
	const { color, visibilityRange } = node.fields;
	let fogType = String(node.fields.fogType).toUpperCase();
	if (fogType !== 'LINEAR' && fogType !== 'EXPONENTIAL') {
		context.warn(
			node,
			`fogType "${node.fields.fogType}" is not LINEAR or EXPONENTIAL; LINEAR used`,
			{
				field: 'fogType',
			},
		);
		fogType = 'LINEAR';
	}
	let fog = null; // visibilityRange 0: no fog (X3D)
	if (visibilityRange > 0) {
		fog =
			fogType === 'LINEAR'
				? new Fog(colorFromX3D(color), 0, visibilityRange)
				: new FogExp2(colorFromX3D(color), exponentialDensity(visibilityRange));
		if (node.def) fog.name = node.def;
	} else if (visibilityRange < 0) {
		context.warn(node, `visibilityRange ${visibilityRange} is below 0; no fog`, {
			field: 'visibilityRange',
		});
	}
	fogsOf(context.shared).push({ fog, color: Array.from(color), fogType, visibilityRange, node });
	return null;
}

/**
 * X3D's exponential fog, exp(−d / (range − d)), reaches 0 at the range; three.js's
 * FogExp2, exp(−(density·d)²), never does. The density makes it leave
 * EXPONENTIAL_VISIBILITY_AT_RANGE of the colour at the range.
 */
function exponentialDensity(visibilityRange) {
	return Math.sqrt(-Math.log(EXPONENTIAL_VISIBILITY_AT_RANGE)) / visibilityRange;
}

const fogsOf = (shared) => shared.fogs ?? (shared.fogs = []);

function afterBuild(context) {
	if (isMainScene(context)) sortBindables(context, fogsOf(context.shared), (entry) => entry.node);
}

export default { type: FogType, build, afterBuild };
