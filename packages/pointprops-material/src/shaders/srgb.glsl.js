// The sRGB transfer functions for GLSL, the one copy in the project: the point
// material's vertex stage and the loader's material patch
// (x3d-loader/src/three/shading/patch.js) both include it. three.js's constants and
// its edge (colorspace_pars_fragment: linear segment up to and including 0.04045
// and 0.0031308); three defines its own only in fragment shaders.
export const srgbTransferFunctions = /* glsl */ `
vec3 x3dSRGBToLinear( vec3 c ) {
	return mix( pow( c * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), c * 0.0773993808, vec3( lessThanEqual( c, vec3( 0.04045 ) ) ) );
}
vec3 x3dLinearToSRGB( vec3 c ) {
	return mix( pow( c, vec3( 0.4166666667 ) ) * 1.055 - vec3( 0.055 ), c * 12.92, vec3( lessThanEqual( c, vec3( 0.0031308 ) ) ) );
}`;
