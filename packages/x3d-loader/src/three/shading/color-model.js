// The colour model: in which space each kind of material mixes its colours.
// X3D browsers (X_ITE's default ColorSpace LINEAR_WHEN_PHYSICAL_MATERIAL, Castle
// Game Engine) light the classic Material, UnlitMaterial, lines and points in
// sRGB — the file's numbers as they are, vertex colours interpolated as sRGB
// values, textures sampled as sRGB — and only PhysicalMaterial in linear RGB.
// That is the loader's default, 'x3d'. 'linear' is three.js's linear workflow:
// every colour is linearised and mixed in linear RGB, as three's own materials do.
// Both use X3D's lighting equation for Material (./x3d_lighting.glsl.js);
// PhysicalMaterial is three's MeshStandardMaterial under three's lights either way.
import { Color, LinearSRGBColorSpace, SRGBColorSpace } from 'three';

export const COLOR_MODELS = Object.freeze(['x3d', 'linear']);

/** The working space of a material: 'srgb' or 'linear'. */
export function materialSpace(colorModel, materialType) {
	if (colorModel === 'linear' || materialType === 'PhysicalMaterial') return 'linear';
	return 'srgb';
}

/** An X3D colour (sRGB numbers) as a three.js Color holding values of `space`. */
export function colorIn(space, rgb) {
	const color = new Color();
	return space === 'srgb'
		? color.setRGB(rgb[0], rgb[1], rgb[2], LinearSRGBColorSpace) // the numbers as they are
		: color.setRGB(rgb[0], rgb[1], rgb[2], SRGBColorSpace);
}
