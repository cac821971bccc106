// The bounding box of a geometry's finite vertices. One loop for every caller:
// PointSet's million-point bounds, CoordinateDouble's centre, X3D's default
// texture mapping and BinaryGeometry's float buffers.

/**
 * Per-axis min and max of the x, y, z of `count` vertices, `stride` values apart
 * from `offset`; vertices with a NaN or an infinity are skipped (the GPU does not
 * draw them either, and they must not make the bounds NaN).
 * @param {ArrayLike<number>} array
 * @returns {{ min: number[], max: number[] }}  min[0] is Infinity when no vertex is finite
 */
export function finiteBox(
	array,
	offset = 0,
	stride = 3,
	count = Math.floor((array.length - offset) / stride),
) {
	let x0 = Infinity;
	let y0 = Infinity;
	let z0 = Infinity;
	let x1 = -Infinity;
	let y1 = -Infinity;
	let z1 = -Infinity;
	const end = offset + count * stride;
	for (let i = offset; i < end; i += stride) {
		const x = array[i];
		const y = array[i + 1];
		const z = array[i + 2];
		// x - x is 0 for finite x and NaN for NaN and ±Infinity.
		if (x - x + (y - y) + (z - z) !== 0) continue;
		if (x < x0) x0 = x;
		if (x > x1) x1 = x;
		if (y < y0) y0 = y;
		if (y > y1) y1 = y;
		if (z < z0) z0 = z;
		if (z > z1) z1 = z;
	}
	return { min: [x0, y0, z0], max: [x1, y1, z1] };
}
