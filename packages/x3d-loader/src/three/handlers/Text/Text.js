// Text (19775-1, 15.4.2): flat text geometry in a bundled or the app's font. The
// layout, geometry and fonts are imported when a scene has Text, not before.
import TextType from '../../../core/nodes/Text/Text.js';

async function geometry(node, context) {
	const { buildText } = await import('../../text/build.js');
	return buildText(node, context);
}

export default { type: TextType, geometry };
