// ImageTexture: the first of its URLs that loads; sRGB, repeat or clamp.
import ImageTextureType from '../../../core/nodes/Texturing/ImageTexture.js';
import { applyTextureProperties } from './properties.js';

async function texture(node, context) {
	const loaded = await context.loadTexture(Array.from(node.fields.url), node);
	if (!loaded) return null;
	if (node.fields.flipVertically) loaded.flipY = !loaded.flipY;
	return applyTextureProperties(loaded, node, context);
}

export default { type: ImageTextureType, texture };
