/**
 * GLSL defining `vec3 x3dSRGBToLinear( vec3 )` and `vec3 x3dLinearToSRGB( vec3 )`: the
 * sRGB transfer functions with three.js's constants, for vertex shaders (three defines
 * its own only in fragment shaders) and shader patches.
 */
export const srgbTransferFunctions: string;
