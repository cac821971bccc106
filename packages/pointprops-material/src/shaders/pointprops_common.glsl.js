// Constants shared by both stages; the same numbers are in reference.js.
export default /* glsl */ `
#define MIN_DENOMINATOR 1e-30
#define MAX_DISTANCE 1e18
`;
