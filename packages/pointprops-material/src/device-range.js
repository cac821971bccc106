// ALIASED_POINT_SIZE_RANGE, queried once per WebGL context ([1, 1023] on
// SwiftShader, [1, 64] or [1, 255] on many GPUs).
const ranges = new WeakMap();

/** @returns {[number, number]} the smallest and largest gl_PointSize the GPU draws */
export function devicePointSizeRange(renderer) {
	const gl = renderer.getContext();
	let range = ranges.get(gl);
	if (!range) {
		const [min, max] = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE);
		range = [min, max];
		ranges.set(gl, range);
	}
	return range;
}
