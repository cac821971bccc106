// Constants of the vertex stage, shared with the material's JavaScript; reference.js
// states the same numbers independently.

/** The attenuation denominator's floor: 0 0 0 gives the formula's limit, max, not NaN. */
export const MIN_DENOMINATOR = 1e-30;
/** Distances are capped here, so c·r² stays finite in float32 and 0·∞ cannot occur. */
export const MAX_DISTANCE = 1e18;

export default /* glsl */ `
#define MIN_DENOMINATOR ${MIN_DENOMINATOR.toExponential()}
#define MAX_DISTANCE ${MAX_DISTANCE.toExponential()}
`;
