// Polygons → triangles. A polygon is a run of "corners" [faceStart[f], faceStart[f + 1]),
// each corner naming a coordinate (cornerCoord). Convex polygons become fans,
// others are cut by three.js's Earcut on the polygon projected onto the plane of
// its Newell normal. Triangles are lists of corner ids, in the polygon's winding.
import { ShapeUtils, Vector2 } from 'three';

/**
 * Newell normal of every face, normalised, in float64 arithmetic (relative to
 * the face's first vertex, so large coordinates keep their precision).
 * A face whose normal is not finite (a NaN or infinite coordinate) or has zero
 * length (collinear or coincident vertices) gets (0, 0, 0) and dead[f] = 1 or 2.
 * @param {ArrayLike<number>} positions  xyz per coordinate
 * @param {Int32Array} cornerCoord
 * @param {Int32Array} faceStart  faceCount + 1 entries
 * @returns {{ normals: Float32Array, dead: Uint8Array, nonFinite: number, zeroArea: number }}
 */
export function faceNormals(positions, cornerCoord, faceStart) {
	const faceCount = faceStart.length - 1;
	const normals = new Float32Array(faceCount * 3);
	const dead = new Uint8Array(faceCount);
	let nonFinite = 0;
	let zeroArea = 0;
	for (let f = 0; f < faceCount; f++) {
		const start = faceStart[f];
		const end = faceStart[f + 1];
		const o = cornerCoord[start] * 3;
		const ox = positions[o];
		const oy = positions[o + 1];
		const oz = positions[o + 2];
		let nx = 0;
		let ny = 0;
		let nz = 0;
		// The edge from the last corner to the first closes the polygon.
		const p = cornerCoord[end - 1] * 3;
		let px = positions[p] - ox;
		let py = positions[p + 1] - oy;
		let pz = positions[p + 2] - oz;
		for (let c = start; c < end; c++) {
			const i = cornerCoord[c] * 3;
			const x = positions[i] - ox;
			const y = positions[i + 1] - oy;
			const z = positions[i + 2] - oz;
			nx += (py - y) * (pz + z);
			ny += (pz - z) * (px + x);
			nz += (px - x) * (py + y);
			px = x;
			py = y;
			pz = z;
		}
		const length = Math.sqrt(nx * nx + ny * ny + nz * nz);
		if (!Number.isFinite(length)) {
			dead[f] = 1;
			nonFinite++;
		} else if (length === 0) {
			dead[f] = 2;
			zeroArea++;
		} else {
			normals[f * 3] = nx / length;
			normals[f * 3 + 1] = ny / length;
			normals[f * 3 + 2] = nz / length;
		}
	}
	return { normals, dead, nonFinite, zeroArea };
}

/**
 * Triangulates faces. Triangles (3 corner ids each) follow each polygon's own
 * winding, so the Newell normal stays their front; `flip` reverses them all
 * (X3D ccw FALSE).
 * @param {ArrayLike<number>} positions
 * @param {Int32Array} cornerCoord
 * @param {Int32Array} faceStart
 * @param {Float32Array} normals  unit face normals (from faceNormals, before any flip)
 * @param {Uint8Array} dead  faces left out
 * @param {{ flip?: boolean, assumeConvex?: boolean, maxConcave?: number }} [options]  assumeConvex: fans without the
 *   test (ElevationGrid quads); maxConcave: concave polygons with more corners are left out (Earcut's worst case is quadratic)
 * @returns {{ triangles: Int32Array, triangleFace: Int32Array, concave: number, tooLarge: number }}
 */
export function triangulate(positions, cornerCoord, faceStart, normals, dead, options = {}) {
	const faceCount = faceStart.length - 1;
	let capacity = 0;
	for (let f = 0; f < faceCount; f++) {
		if (!dead[f]) capacity += Math.max(0, faceStart[f + 1] - faceStart[f] - 2);
	}
	const triangles = new Int32Array(capacity * 3);
	const triangleFace = new Int32Array(capacity);
	let t = 0;
	let concave = 0;
	let tooLarge = 0;
	const flip = Boolean(options.flip);
	const maxConcave = options.maxConcave ?? Infinity;
	for (let f = 0; f < faceCount; f++) {
		if (dead[f]) continue;
		const start = faceStart[f];
		const n = faceStart[f + 1] - start;
		if (n < 3) continue;
		if (n === 3 || options.assumeConvex) {
			for (let i = 1; i < n - 1; i++) {
				triangles[t * 3] = start;
				triangles[t * 3 + 1] = start + i;
				triangles[t * 3 + 2] = start + i + 1;
				triangleFace[t++] = f;
			}
			continue;
		}
		const axis = dominantAxis(normals, f);
		if (isConvex(positions, cornerCoord, start, n, axis, normals[f * 3 + axis] > 0 ? 1 : -1)) {
			for (let i = 1; i < n - 1; i++) {
				triangles[t * 3] = start;
				triangles[t * 3 + 1] = start + i;
				triangles[t * 3 + 2] = start + i + 1;
				triangleFace[t++] = f;
			}
			continue;
		}
		concave++;
		if (n > maxConcave) {
			tooLarge++;
			continue;
		}
		t = earcutFace(positions, cornerCoord, start, n, axis, normals, f, triangles, triangleFace, t);
	}
	if (flip) {
		for (let i = 0; i < t * 3; i += 3) {
			const b = triangles[i + 1];
			triangles[i + 1] = triangles[i + 2];
			triangles[i + 2] = b;
		}
	}
	return {
		triangles: t * 3 === triangles.length ? triangles : triangles.slice(0, t * 3),
		triangleFace: t === triangleFace.length ? triangleFace : triangleFace.slice(0, t),
		concave,
		tooLarge,
	};
}

/** The axis (0 x, 1 y, 2 z) along which the face normal is largest: the one dropped to project. */
function dominantAxis(normals, f) {
	const ax = Math.abs(normals[f * 3]);
	const ay = Math.abs(normals[f * 3 + 1]);
	const az = Math.abs(normals[f * 3 + 2]);
	return ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
}

// Projection dropping `axis`, keeping orientation: the 2D signed area has the
// sign of the normal's `axis` component. Drop x → (y, z), y → (z, x), z → (x, y).
const U_OF = [1, 2, 0];
const V_OF = [2, 0, 1];

/**
 * Convex (and simple) in projection: every turn the same way as the polygon
 * (collinear or repeated points allowed), and the edge directions along u
 * change sign at most twice (which rules out stars, whose turns all agree).
 */
function isConvex(positions, cornerCoord, start, n, axis, orientation) {
	const u = U_OF[axis];
	const v = V_OF[axis];
	let i = cornerCoord[start + n - 2] * 3;
	let j = cornerCoord[start + n - 1] * 3;
	let ex = positions[j + u] - positions[i + u];
	let ey = positions[j + v] - positions[i + v];
	let lastSign = 0;
	let firstSign = 0;
	let changes = 0;
	for (let c = 0; c < n; c++) {
		i = j;
		j = cornerCoord[start + c] * 3;
		const fx = positions[j + u] - positions[i + u];
		const fy = positions[j + v] - positions[i + v];
		const cross = ex * fy - ey * fx;
		if (cross * orientation < 0) {
			// A turn against the polygon's winding, beyond rounding of nearly collinear points.
			const scale = (Math.abs(ex) + Math.abs(ey)) * (Math.abs(fx) + Math.abs(fy));
			if (-cross * orientation > scale * 1e-12) return false;
		}
		const sign = fx > 0 ? 1 : fx < 0 ? -1 : 0;
		if (sign !== 0) {
			if (firstSign === 0) firstSign = sign;
			else if (sign !== lastSign) changes++;
			lastSign = sign;
		}
		if (fx !== 0 || fy !== 0) {
			ex = fx;
			ey = fy;
		}
	}
	if (lastSign !== 0 && lastSign !== firstSign) changes++;
	return changes <= 2;
}

const contour = [];

/** Earcut on the projected polygon; triangles turned to the polygon's winding. Returns the new triangle count. */
function earcutFace(
	positions,
	cornerCoord,
	start,
	n,
	axis,
	normals,
	f,
	triangles,
	triangleFace,
	t,
) {
	const u = U_OF[axis];
	const v = V_OF[axis];
	const orientation = normals[f * 3 + axis] > 0 ? 1 : -1;
	contour.length = n;
	for (let c = 0; c < n; c++) {
		const i = cornerCoord[start + c] * 3;
		const point = contour[c] ?? (contour[c] = new Vector2());
		point.set(positions[i + u], positions[i + v]);
	}
	// ShapeUtils drops a last point equal to the first: the remaining indices still hold.
	const faces = ShapeUtils.triangulateShape(contour.slice(0, n), []);
	for (const [a, b, c] of faces) {
		if (t >= triangleFace.length) break; // never for Earcut's n − 2 triangles; a guard all the same
		const pa = contour[a];
		const pb = contour[b];
		const pc = contour[c];
		const area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
		const swap = area * orientation < 0;
		triangles[t * 3] = start + a;
		triangles[t * 3 + 1] = start + (swap ? c : b);
		triangles[t * 3 + 2] = start + (swap ? b : c);
		triangleFace[t++] = f;
	}
	contour.length = 0;
	return t;
}
