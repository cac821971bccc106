// Colour tables for attribute colours, plain data with no three.js so that the
// float64 reference (reference.js) and the material read the same numbers.
//
// Classification: the class names are ASPRS LAS 1.4 R15, Table 17 (point data
// record formats 6–10; formats 0–5 share 0–12). The specification gives no
// colours; these are QGIS's defaults for classes 0–18
// (QgsPointCloudClassifiedRenderer::defaultCategories(), src/core/pointcloud/
// qgspointcloudclassifiedrenderer.cpp, GPL-2.0 software; the colours are facts
// restated here), the palette most survey users already know. Reserved classes
// 19–63 and user classes 64–255 have no standard colour: they get a golden-angle
// hue (class × 137.507764°), so neighbouring user classes differ.
//
// Gradients: 52 samples (table indices 0, 5, …, 250, 255, at t = index / 255) of
// matplotlib's 256-entry tables — viridis and inferno (Smith & van der Walt, CC0)
// and turbo (Mikhailov, Google, Apache-2.0) — rounded to 8-bit sRGB. Between
// samples the gradient interpolates linearly in sRGB, as matplotlib's
// ListedColormap lookups do; the largest difference from the 256-entry tables is
// 1.2/255 (measured over all 256 entries; 17 samples would be 6.5/255).

/** [class, name, sRGB hex] for the ASPRS standard classes 0–18. */
export const ASPRS_CLASSES = Object.freeze([
	[0, 'Created, never classified', 0xbababa],
	[1, 'Unclassified', 0xaaaaaa],
	[2, 'Ground', 0xaa5500],
	[3, 'Low vegetation', 0x00aaaa],
	[4, 'Medium vegetation', 0x55ff55],
	[5, 'High vegetation', 0x00aa00],
	[6, 'Building', 0xff5555],
	[7, 'Low point (noise)', 0xaa0000],
	[8, 'Reserved (model key-point)', 0x555555],
	[9, 'Water', 0x55ffff],
	[10, 'Rail', 0xaa00aa],
	[11, 'Road surface', 0x000000],
	[12, 'Reserved (overlap)', 0x555555],
	[13, 'Wire – guard (shield)', 0xffff55],
	[14, 'Wire – conductor (phase)', 0xffff55],
	[15, 'Transmission tower', 0xff55ff],
	[16, 'Wire-structure connector', 0xffff55],
	[17, 'Bridge deck', 0x5555ff],
	[18, 'High noise', 0x646464],
]);

/** Classes are 8-bit (LAS 1.4 formats 6–10): 256 entries. */
export const CLASS_COUNT = 256;

/** The name of a class: the ASPRS name, 'Reserved' for 19–63, else 'User class n'. */
export function className(classValue) {
	const standard = ASPRS_CLASSES[classValue];
	if (standard) return standard[1];
	return classValue < 64 ? `Reserved (${classValue})` : `User class ${classValue}`;
}

/** The default sRGB colour of a class, as 8-bit [r, g, b]. */
export function defaultClassColor(classValue) {
	const standard = ASPRS_CLASSES[classValue];
	if (standard) return hexToBytes(standard[2]);
	return hslToBytes(((classValue * 137.507764) % 360) / 360, 0.65, 0.55);
}

/** Gradient stops as [t, sRGB hex]; t ascending in [0, 1]. */
export const GRADIENTS = Object.freeze({
	viridis: samples([
		0x440154, 0x46085c, 0x471063, 0x481769, 0x481d6f, 0x482475, 0x472a7a, 0x46307e, 0x453781,
		0x433d84, 0x414287, 0x3f4889, 0x3d4e8a, 0x3a538b, 0x38598c, 0x355e8d, 0x33638d, 0x31688e,
		0x2e6d8e, 0x2c718e, 0x2a768e, 0x297b8e, 0x27808e, 0x25848e, 0x23898e, 0x218e8d, 0x20928c,
		0x1f978b, 0x1e9c89, 0x1fa188, 0x21a585, 0x24aa83, 0x28ae80, 0x2eb37c, 0x35b779, 0x3dbc74,
		0x46c06f, 0x50c46a, 0x5ac864, 0x65cb5e, 0x70cf57, 0x7cd250, 0x89d548, 0x95d840, 0xa2da37,
		0xb0dd2f, 0xbddf26, 0xcae11f, 0xd8e219, 0xe5e419, 0xf1e51d, 0xfde725,
	]),
	inferno: samples([
		0x000004, 0x02020c, 0x050417, 0x0a0722, 0x10092d, 0x160b39, 0x1e0c45, 0x260c51, 0x2f0a5b,
		0x380962, 0x400a67, 0x490b6a, 0x510e6c, 0x59106e, 0x61136e, 0x69166e, 0x71196e, 0x781c6d,
		0x801f6c, 0x88226a, 0x902568, 0x982766, 0xa02a63, 0xa82e5f, 0xb0315b, 0xb73557, 0xbf3952,
		0xc63d4d, 0xcc4248, 0xd34743, 0xd94d3d, 0xdf5337, 0xe45a31, 0xe9612b, 0xed6925, 0xf1711f,
		0xf47918, 0xf78212, 0xf98b0b, 0xfa9407, 0xfb9d07, 0xfca60c, 0xfcb014, 0xfbba1f, 0xfac42a,
		0xf8cd37, 0xf6d746, 0xf4e156, 0xf2ea69, 0xf2f27d, 0xf5f992, 0xfcffa4,
	]),
	turbo: samples([
		0x30123b, 0x36215f, 0x3b2f80, 0x3f3e9c, 0x424bb5, 0x4559cb, 0x4666dd, 0x4773eb, 0x4680f6,
		0x458cfd, 0x4099ff, 0x38a5fb, 0x2fb2f4, 0x27bee9, 0x1fc9dd, 0x1ad4d0, 0x18ddc2, 0x1ae4b6,
		0x22ebaa, 0x2ff19b, 0x3ff68a, 0x52fa7a, 0x65fd69, 0x79fe59, 0x8bff4b, 0x9cfe40, 0xa9fb39,
		0xb7f735, 0xc3f134, 0xd0ea34, 0xdbe236, 0xe5d938, 0xeecf3a, 0xf5c53a, 0xfaba39, 0xfdae35,
		0xfea130, 0xfe932a, 0xfc8423, 0xf9751d, 0xf46617, 0xef5811, 0xe84b0c, 0xe14109, 0xd83706,
		0xce2d04, 0xc32503, 0xb71d02, 0xa91601, 0x9b0f01, 0x8b0902, 0x7a0403,
	]),
	grayscale: Object.freeze([
		[0, 0x000000],
		[1, 0xffffff],
	]),
});

/** The most stops a gradient may have (uniform arrays in the vertex shader). */
export const MAX_GRADIENT_STOPS = 64;

/** Evenly spaced colours: t = i / (n − 1). */
function samples(colors) {
	return Object.freeze(colors.map((color, i) => [i / (colors.length - 1), color]));
}

export function hexToBytes(hex) {
	return [(hex >> 16) & 255, (hex >> 8) & 255, hex & 255];
}

function hslToBytes(h, s, l) {
	const a = s * Math.min(l, 1 - l);
	const channel = (n) => {
		const k = (n + h * 12) % 12;
		return Math.round((l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))) * 255);
	};
	return [channel(0), channel(8), channel(4)];
}
