// Texturing component. TextureTransform, TextureCoordinate and TextureProperties are read by others.
import {
	TextureCoordinate,
	TextureProperties,
	TextureTransform,
} from '../../../core/nodes/Texturing/index.js';
import ImageTextureHandler from './ImageTexture.js';
import PixelTextureHandler from './PixelTexture.js';

export const texturingHandlers = [
	ImageTextureHandler,
	PixelTextureHandler,
	{ type: TextureTransform },
	{ type: TextureCoordinate },
	{ type: TextureProperties },
];
