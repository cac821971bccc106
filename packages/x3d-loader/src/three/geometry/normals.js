// Generated normals: X3D's crease angle. A corner's normal is the average of the
// normals of the faces that share its coordinate and make an angle of at most
// creaseAngle with its own face (19775-1, 13.3.6: smooth across edges whose
// faces meet at less than the crease angle; 0 is faceted, π smooth everywhere).

/** The face of every corner, from faceStart (faceCount + 1 entries). */
export function cornerFaces(faceStart) {
	const faceCount = faceStart.length - 1;
	const cornerFace = new Int32Array(faceStart[faceCount]);
	for (let f = 0; f < faceCount; f++) cornerFace.fill(f, faceStart[f], faceStart[f + 1]);
	return cornerFace;
}

/**
 * Corners grouped by the coordinate they name (compressed rows: the corners of
 * coordinate v are corners[offsets[v] .. offsets[v + 1])), those of dead faces left out.
 * @param {Int32Array} cornerCoord
 * @param {number} coordCount
 * @param {Int32Array} cornerFace
 * @param {Uint8Array} dead
 */
export function cornersByCoord(cornerCoord, coordCount, cornerFace, dead) {
	const offsets = new Int32Array(coordCount + 1);
	const n = cornerCoord.length;
	for (let c = 0; c < n; c++) if (!dead[cornerFace[c]]) offsets[cornerCoord[c] + 1]++;
	for (let v = 0; v < coordCount; v++) offsets[v + 1] += offsets[v];
	const fill = offsets.slice(0, coordCount);
	const corners = new Int32Array(offsets[coordCount]);
	for (let c = 0; c < n; c++) if (!dead[cornerFace[c]]) corners[fill[cornerCoord[c]]++] = c;
	return { offsets, corners };
}

/** Angles a hair above the crease angle still count as below it (text values like 0.785398 for π/4). */
const COS_TOLERANCE = 1e-6;

/**
 * Normals per corner (xyz), from unit face normals and the crease angle.
 * @param {Float32Array} normals  unit face normals, already facing the front (ccw applied)
 * @param {Int32Array} cornerFace
 * @param {{ offsets: Int32Array, corners: Int32Array }} groups  from cornersByCoord
 * @param {number} creaseAngle  radians; ≤ 0 flat, ≥ π smooth everywhere
 * @returns {Float32Array}
 */
export function creaseNormals(normals, cornerFace, groups, creaseAngle) {
	const out = new Float32Array(cornerFace.length * 3);
	const { offsets, corners } = groups;
	const vertexCount = offsets.length - 1;
	if (!(creaseAngle > 0)) {
		for (let c = 0; c < cornerFace.length; c++) {
			const f = cornerFace[c] * 3;
			out[c * 3] = normals[f];
			out[c * 3 + 1] = normals[f + 1];
			out[c * 3 + 2] = normals[f + 2];
		}
		return out;
	}
	if (creaseAngle >= Math.PI) {
		for (let v = 0; v < vertexCount; v++) {
			const start = offsets[v];
			const end = offsets[v + 1];
			let x = 0;
			let y = 0;
			let z = 0;
			for (let k = start; k < end; k++) {
				const f = cornerFace[corners[k]] * 3;
				x += normals[f];
				y += normals[f + 1];
				z += normals[f + 2];
			}
			const length = Math.sqrt(x * x + y * y + z * z);
			for (let k = start; k < end; k++) {
				const c = corners[k];
				if (length > 1e-12) {
					out[c * 3] = x / length;
					out[c * 3 + 1] = y / length;
					out[c * 3 + 2] = z / length;
				} else {
					// Opposite faces cancel out: each keeps its own.
					const f = cornerFace[c] * 3;
					out[c * 3] = normals[f];
					out[c * 3 + 1] = normals[f + 1];
					out[c * 3 + 2] = normals[f + 2];
				}
			}
		}
		return out;
	}
	const cosCrease = Math.cos(creaseAngle) - COS_TOLERANCE;
	const tree = new NormalTree(normals, cosCrease);
	for (let v = 0; v < vertexCount; v++) {
		const start = offsets[v];
		const end = offsets[v + 1];
		// Many faces round one vertex (a fan of 50,000 triangles): a tree over their
		// normals, instead of comparing every pair.
		if (end - start > TREE_FROM) tree.fill(corners, cornerFace, start, end);
		for (let k = start; k < end; k++) {
			const c = corners[k];
			const f = cornerFace[c] * 3;
			const ax = normals[f];
			const ay = normals[f + 1];
			const az = normals[f + 2];
			let x = 0;
			let y = 0;
			let z = 0;
			if (end - start > TREE_FROM) {
				const sum = tree.sumNear(ax, ay, az);
				x = sum[0];
				y = sum[1];
				z = sum[2];
			} else {
				for (let m = start; m < end; m++) {
					const g = cornerFace[corners[m]] * 3;
					const bx = normals[g];
					const by = normals[g + 1];
					const bz = normals[g + 2];
					if (ax * bx + ay * by + az * bz >= cosCrease) {
						x += bx;
						y += by;
						z += bz;
					}
				}
			}
			const length = Math.sqrt(x * x + y * y + z * z);
			if (length > 1e-12) {
				out[c * 3] = x / length;
				out[c * 3 + 1] = y / length;
				out[c * 3 + 2] = z / length;
			} else {
				out[c * 3] = ax;
				out[c * 3 + 1] = ay;
				out[c * 3 + 2] = az;
			}
		}
	}
	return out;
}

/** Corners round one vertex above which their normals go through a NormalTree. */
const TREE_FROM = 48;
/** Normals in a leaf of the tree. */
const LEAF = 8;

/**
 * A k-d tree over the unit normals of the faces round one vertex, each node
 * with its bounding box and the sum of its normals. A query (the normals within
 * the crease angle of one) adds whole nodes that lie within the distance that
 * angle makes between unit vectors, skips those beyond it, and tests one by one
 * only the normals of leaves the boundary cuts: about k·log k for a vertex of k
 * faces where comparing every pair is k².
 */
class NormalTree {
	constructor(normals, cosCrease) {
		this.normals = normals;
		this.cosCrease = cosCrease;
		// |a − b|² = 2 − 2 a·b for unit vectors: the dot test as a distance.
		this.reach2 = Math.max(0, 2 - 2 * cosCrease);
		this.sum = [0, 0, 0];
	}

	fill(corners, cornerFace, start, end) {
		const count = end - start;
		this.faces = new Int32Array(count);
		for (let k = 0; k < count; k++) this.faces[k] = cornerFace[corners[start + k]] * 3;
		// Nodes: [from, to, left, right], box min/max and sums, in flat arrays.
		const capacity = 2 * Math.ceil(count / LEAF) * 2 + 2;
		this.range = new Int32Array(capacity * 4);
		this.box = new Float64Array(capacity * 9);
		this.nodeCount = 0;
		this.#build(0, count);
	}

	#build(from, to) {
		const node = this.nodeCount++;
		const n = this.normals;
		const faces = this.faces;
		const box = this.box;
		const b = node * 9;
		box.fill(Infinity, b, b + 3);
		box.fill(-Infinity, b + 3, b + 6);
		box.fill(0, b + 6, b + 9);
		for (let k = from; k < to; k++) {
			const f = faces[k];
			for (let axis = 0; axis < 3; axis++) {
				const value = n[f + axis];
				if (value < box[b + axis]) box[b + axis] = value;
				if (value > box[b + 3 + axis]) box[b + 3 + axis] = value;
				box[b + 6 + axis] += value;
			}
		}
		const r = node * 4;
		this.range[r] = from;
		this.range[r + 1] = to;
		this.range[r + 2] = -1;
		this.range[r + 3] = -1;
		if (to - from <= LEAF) return node;
		let axis = 0;
		for (let i = 1; i < 3; i++)
			if (box[b + 3 + i] - box[b + i] > box[b + 3 + axis] - box[b + axis]) axis = i;
		const part = Array.from(faces.subarray(from, to)).sort((p, q) => n[p + axis] - n[q + axis]);
		faces.set(part, from);
		const middle = (from + to) >> 1;
		this.range[r + 2] = this.#build(from, middle);
		this.range[r + 3] = this.#build(middle, to);
		return node;
	}

	/** The sum of the normals within the crease angle of (ax, ay, az). */
	sumNear(ax, ay, az) {
		const sum = this.sum;
		sum[0] = sum[1] = sum[2] = 0;
		const { normals: n, faces, box, range, cosCrease, reach2 } = this;
		const stack = [0];
		while (stack.length) {
			const node = stack.pop();
			const b = node * 9;
			let near = 0;
			let far = 0;
			for (let axis = 0; axis < 3; axis++) {
				const value = axis === 0 ? ax : axis === 1 ? ay : az;
				const low = box[b + axis];
				const high = box[b + 3 + axis];
				const d = value < low ? low - value : value > high ? value - high : 0;
				const e = Math.max(Math.abs(value - low), Math.abs(value - high));
				near += d * d;
				far += e * e;
			}
			if (near > reach2 * (1 + 1e-9) + 1e-12) continue;
			if (far < reach2 * (1 - 1e-6)) {
				sum[0] += box[b + 6];
				sum[1] += box[b + 7];
				sum[2] += box[b + 8];
				continue;
			}
			const r = node * 4;
			if (range[r + 2] >= 0) {
				stack.push(range[r + 2], range[r + 3]);
				continue;
			}
			for (let k = range[r]; k < range[r + 1]; k++) {
				const f = faces[k];
				if (ax * n[f] + ay * n[f + 1] + az * n[f + 2] >= cosCrease) {
					sum[0] += n[f];
					sum[1] += n[f + 1];
					sum[2] += n[f + 2];
				}
			}
		}
		return sum;
	}
}
