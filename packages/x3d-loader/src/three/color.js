// X3D colours are sRGB; three.js works in linear sRGB (ColorManagement). These
// helpers convert at the boundary, once per value.
import { Color, SRGBColorSpace } from 'three';

/** An X3D SFColor ([r, g, b] in sRGB) as a three.js Color in the working (linear) space. */
export function colorFromX3D(rgb) {
	return new Color().setRGB(rgb[0], rgb[1], rgb[2], SRGBColorSpace);
}

/** sRGB → linear for one component in [0, 1] (the sRGB transfer function). */
export function srgbToLinear(c) {
	return c < 0.04045 ? c * 0.0773993808 : Math.pow(c * 0.9478672986 + 0.0521327014, 2.4);
}

/**
 * Converts a flat array of sRGB colours (3 or 4 components; alpha stays linear) to linear, into a new Float32Array.
 * @param {ArrayLike<number>} colors
 * @param {number} components  3 or 4
 */
export function linearColors(colors, components) {
	const out = new Float32Array(colors.length);
	for (let i = 0; i < colors.length; i++) {
		out[i] = components === 4 && i % 4 === 3 ? colors[i] : srgbToLinear(colors[i]);
	}
	return out;
}
