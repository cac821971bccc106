// Cylinder and Cone in X3D's layout and texture mapping (19775-1, 13.3.2 Cone,
// 13.3.3 Cylinder), with each part (side, top, bottom) present only when asked
// for. three.js's CylinderGeometry differs: its side seam is at +Z and its caps
// are mapped turned by 90°, and its caps can only be left out together.
//
// Side: S wraps counterclockwise seen from above, from 0 at the back (−Z)
// through −X (0.25), +Z (0.5) and +X (0.75); T from 0 at the bottom to 1 at the
// top. Caps: the unit square centred on the cap, 2·radius wide; the top reads
// upright with the top tilted towards +Z (S along +X, T along −Z), the bottom with
// the top tilted towards −Z (S along +X, T along +Z).
import { BufferAttribute, BufferGeometry, Float32BufferAttribute } from 'three';
import { indexArray } from './indexed.js';
import { limitOf } from '../limits.js';

/**
 * X3DOM's subdivision of a round primitive, within maxPrimitiveVertices: more is
 * a warning and the most the limit allows (a file's subdivision='1e7' is not GBs).
 * @param {number} requested  segments (or bands) asked for
 * @param {number} verticesPer  vertices each segment costs
 */
export function boundedSubdivision(requested, verticesPer, node, context, field = 'subdivision') {
	const max = limitOf(context.options, 'maxPrimitiveVertices');
	if (!(requested * verticesPer > max)) return requested;
	const bounded = Math.max(1, Math.floor(max / verticesPer));
	context.warn(
		node,
		`${field} ${requested} makes more than ${max} vertices (maxPrimitiveVertices); ${bounded} used`,
		{ field },
	);
	return bounded;
}

/**
 * @param {{ bottomRadius: number, topRadius: number, height: number, side: boolean, top: boolean, bottom: boolean, segments: number }} options
 *   topRadius 0 makes a cone (its apex gets one vertex per side segment, each with that segment's normal)
 * @returns {BufferGeometry | null}  null when no part is asked for
 */
export function roundGeometry({ bottomRadius, topRadius, height, side, top, bottom, segments }) {
	const n = Math.max(3, Math.floor(segments));
	const cone = topRadius === 0;
	const topCap = top && !cone;
	const capVertices = n + 2; // centre and n + 1 ring vertices (the seam twice keeps the loop simple)
	let vertexCount = 0;
	let indexCount = 0;
	if (side) {
		vertexCount += cone ? n + 1 + n : 2 * (n + 1);
		indexCount += cone ? 3 * n : 6 * n;
	}
	if (topCap) {
		vertexCount += capVertices;
		indexCount += 3 * n;
	}
	if (bottom) {
		vertexCount += capVertices;
		indexCount += 3 * n;
	}
	if (vertexCount === 0) return null;
	const mesh = meshWriter(vertexCount, indexCount);
	const half = height / 2;
	if (side) roundSide(mesh, n, bottomRadius, topRadius, height);
	if (topCap) roundCap(mesh, n, topRadius, half, 1);
	if (bottom) roundCap(mesh, n, bottomRadius, -half, -1);
	return mesh.geometry();
}

// Direction at S = s: −Z at 0, −X at 0.25, +Z at 0.5, +X at 0.75.
const dx = (s) => -Math.sin(2 * Math.PI * s);
const dz = (s) => -Math.cos(2 * Math.PI * s);

/** Position, normal and uv arrays of a known size, filled vertex by vertex, and the index. */
function meshWriter(vertexCount, indexCount) {
	const position = new Float32Array(vertexCount * 3);
	const normal = new Float32Array(vertexCount * 3);
	const uv = new Float32Array(vertexCount * 2);
	const index = indexArray(indexCount, vertexCount);
	let v = 0;
	let i = 0;
	return {
		/** Adds a vertex; returns its number. */
		put(x, y, z, nx, ny, nz, s, t) {
			position[v * 3] = x;
			position[v * 3 + 1] = y;
			position[v * 3 + 2] = z;
			normal[v * 3] = nx;
			normal[v * 3 + 1] = ny;
			normal[v * 3 + 2] = nz;
			uv[v * 2] = s;
			uv[v * 2 + 1] = t;
			return v++;
		},
		get next() {
			return v;
		},
		triangle(a, b, c) {
			index[i++] = a;
			index[i++] = b;
			index[i++] = c;
		},
		geometry() {
			const geometry = new BufferGeometry();
			geometry.setAttribute('position', new Float32BufferAttribute(position, 3));
			geometry.setAttribute('normal', new Float32BufferAttribute(normal, 3));
			geometry.setAttribute('uv', new Float32BufferAttribute(uv, 2));
			geometry.setIndex(new BufferAttribute(index, 1));
			geometry.computeBoundingBox();
			geometry.computeBoundingSphere();
			return geometry;
		},
	};
}

/** The side: a ring at the bottom, and a ring at the top or (a cone) one apex vertex per segment. */
function roundSide(mesh, n, bottomRadius, topRadius, height) {
	const half = height / 2;
	// Side normals lean up by the slope: (h·radial, r_bottom − r_top) normalised.
	const rise = bottomRadius - topRadius;
	const length = Math.hypot(height, rise);
	const nr = height / length;
	const ny = rise / length;
	const ring = (radius, y, t) => {
		const first = mesh.next;
		for (let k = 0; k <= n; k++) {
			const s = k / n;
			const x = dx(s);
			const z = dz(s);
			mesh.put(radius * x, y, radius * z, nr * x, ny, nr * z, s, t);
		}
		return first;
	};
	const bottomRow = ring(bottomRadius, -half, 0);
	if (topRadius === 0) {
		const apex = mesh.next;
		for (let k = 0; k < n; k++) {
			const s = (k + 0.5) / n;
			mesh.put(0, half, 0, nr * dx(s), ny, nr * dz(s), s, 1);
		}
		for (let k = 0; k < n; k++) mesh.triangle(bottomRow + k, bottomRow + k + 1, apex + k);
		return;
	}
	const topRow = ring(topRadius, half, 1);
	// Seen from outside S grows to the right: bottom k, bottom k+1, top k+1, top k.
	for (let k = 0; k < n; k++) {
		mesh.triangle(bottomRow + k, bottomRow + k + 1, topRow + k + 1);
		mesh.triangle(bottomRow + k, topRow + k + 1, topRow + k);
	}
}

/** A cap at height y facing `up` (1: +Y, the top; −1: −Y, the bottom): a centre and a ring. */
function roundCap(mesh, n, radius, y, up) {
	const centre = mesh.put(0, y, 0, 0, up, 0, 0.5, 0.5);
	for (let k = 0; k <= n; k++) {
		const s = k / n;
		const x = dx(s);
		const z = dz(s);
		mesh.put(radius * x, y, radius * z, 0, up, 0, 0.5 + x / 2, 0.5 - (up * z) / 2);
	}
	// Growing S turns counterclockwise seen from above: centre, k, k+1 faces +Y.
	for (let k = 0; k < n; k++) {
		if (up > 0) mesh.triangle(centre, centre + 1 + k, centre + 2 + k);
		else mesh.triangle(centre, centre + 2 + k, centre + 1 + k);
	}
}
