// X3D colours are sRGB; three.js works in linear sRGB (ColorManagement). These
// helpers convert at the boundary, once per value.
import { Color, SRGBColorSpace } from 'three';
import { srgbToLinear } from '@pointprops/pointprops-material/reference';

/** An X3D SFColor ([r, g, b] in sRGB) as a three.js Color in the working (linear) space. */
export function colorFromX3D(rgb) {
	return new Color().setRGB(rgb[0], rgb[1], rgb[2], SRGBColorSpace);
}

/** sRGB → linear for one component in [0, 1]: the project's one JavaScript copy, with three.js's constants. */
export { srgbToLinear };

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
