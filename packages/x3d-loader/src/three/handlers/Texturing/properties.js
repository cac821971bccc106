// Wrapping, filtering and colour space shared by the texture nodes.
import {
	ClampToEdgeWrapping,
	LinearFilter,
	LinearMipmapLinearFilter,
	MirroredRepeatWrapping,
	NearestFilter,
	NearestMipmapNearestFilter,
	RepeatWrapping,
	SRGBColorSpace,
} from 'three';

const WRAP = {
	REPEAT: RepeatWrapping,
	CLAMP: ClampToEdgeWrapping,
	CLAMP_TO_EDGE: ClampToEdgeWrapping,
	CLAMP_TO_BOUNDARY: ClampToEdgeWrapping,
	MIRRORED_REPEAT: MirroredRepeatWrapping,
};
// X3DOM also takes NEAREST and LINEAR.
const MAG = {
	AVG_PIXEL: LinearFilter,
	NEAREST_PIXEL: NearestFilter,
	NICEST: LinearFilter,
	FASTEST: LinearFilter,
	DEFAULT: LinearFilter,
	NEAREST: NearestFilter,
	LINEAR: LinearFilter,
};
const MIN = {
	AVG_PIXEL: LinearFilter,
	NEAREST_PIXEL: NearestFilter,
	AVG_PIXEL_AVG_MIPMAP: LinearMipmapLinearFilter,
	NEAREST_PIXEL_NEAREST_MIPMAP: NearestMipmapNearestFilter,
	NICEST: LinearMipmapLinearFilter,
	FASTEST: LinearMipmapLinearFilter,
	DEFAULT: LinearMipmapLinearFilter,
	NEAREST: NearestFilter,
	LINEAR: LinearFilter,
};

/** X3D textures are sRGB images; repeatS/repeatT or TextureProperties decide wrapping and filters. */
export function applyTextureProperties(texture, node, context) {
	texture.colorSpace = SRGBColorSpace;
	texture.wrapS = node.fields.repeatS ? RepeatWrapping : ClampToEdgeWrapping;
	texture.wrapT = node.fields.repeatT ? RepeatWrapping : ClampToEdgeWrapping;
	const properties = node.fields.textureProperties;
	if (properties?.known) {
		const f = properties.fields;
		texture.wrapS = pick(
			WRAP,
			f.boundaryModeS,
			texture.wrapS,
			properties,
			'boundaryModeS',
			context,
		);
		texture.wrapT = pick(
			WRAP,
			f.boundaryModeT,
			texture.wrapT,
			properties,
			'boundaryModeT',
			context,
		);
		texture.magFilter = pick(
			MAG,
			f.magnificationFilter,
			texture.magFilter,
			properties,
			'magnificationFilter',
			context,
		);
		texture.minFilter = pick(
			MIN,
			f.minificationFilter,
			texture.minFilter,
			properties,
			'minificationFilter',
			context,
		);
		texture.generateMipmaps =
			f.generateMipMaps ||
			texture.minFilter === LinearMipmapLinearFilter ||
			texture.minFilter === NearestMipmapNearestFilter;
		texture.anisotropy = Math.max(1, f.anisotropicDegree);
	}
	texture.needsUpdate = true;
	return texture;
}

function pick(table, value, fallback, node, field, context) {
	const key = String(value).toUpperCase();
	if (key in table) return table[key];
	context.warn(node, `unknown value "${value}"`, { field });
	return fallback;
}
