// PixelTexture: an SFImage (width height components, then pixels packed as
// integers, first pixel at the lower left) as an RGBA DataTexture.
import { DataTexture, RGBAFormat, UnsignedByteType } from 'three';
import { limitOf } from '../../limits.js';
import PixelTextureType from '../../../core/nodes/Texturing/PixelTexture.js';
import { applyTextureProperties } from './properties.js';

/** SFImage pixels to RGBA8 rows, bottom row first (as DataTexture with flipY false expects). */
function imageToRGBA({ width, height, components, pixels }) {
	const rgba = new Uint8Array(width * height * 4);
	for (let i = 0; i < width * height; i++) {
		const p = pixels[i] >>> 0;
		let r, g, b, a;
		switch (components) {
			case 1:
				r = g = b = p & 0xff;
				a = 255;
				break;
			case 2:
				r = g = b = (p >>> 8) & 0xff;
				a = p & 0xff;
				break;
			case 3:
				r = (p >>> 16) & 0xff;
				g = (p >>> 8) & 0xff;
				b = p & 0xff;
				a = 255;
				break;
			default:
				r = (p >>> 24) & 0xff;
				g = (p >>> 16) & 0xff;
				b = (p >>> 8) & 0xff;
				a = p & 0xff;
		}
		rgba.set([r, g, b, a], i * 4);
	}
	return rgba;
}

async function texture(node, context) {
	const image = node.fields.image;
	if (
		!image ||
		image.width <= 0 ||
		image.height <= 0 ||
		image.components < 1 ||
		image.components > 4
	) {
		context.warn(node, 'empty or invalid image; drawn without a texture', { field: 'image' });
		return null;
	}
	const max = limitOf(context.options, 'maxTexturePixels');
	if (image.width * image.height > max) {
		context.warn(
			node,
			`${image.width}×${image.height} pixels is more than ${max} (maxTexturePixels); drawn without a texture`,
			{ field: 'image' },
		);
		return null;
	}
	const result = new DataTexture(
		imageToRGBA(image),
		image.width,
		image.height,
		RGBAFormat,
		UnsignedByteType,
	);
	result.userData.components = image.components;
	result.needsUpdate = true;
	return applyTextureProperties(result, node, context);
}

export default { type: PixelTextureType, texture };
