// The Texturing component's node types.
import ImageTexture from './ImageTexture.js';
import PixelTexture from './PixelTexture.js';
import TextureTransform from './TextureTransform.js';
import TextureCoordinate from './TextureCoordinate.js';
import TextureProperties from './TextureProperties.js';

export { ImageTexture, PixelTexture, TextureTransform, TextureCoordinate, TextureProperties };
export const texturingNodes = [
	ImageTexture,
	PixelTexture,
	TextureTransform,
	TextureCoordinate,
	TextureProperties,
];
