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
	for (let v = 0; v < vertexCount; v++) {
		const start = offsets[v];
		const end = offsets[v + 1];
		for (let k = start; k < end; k++) {
			const c = corners[k];
			const f = cornerFace[c] * 3;
			const ax = normals[f];
			const ay = normals[f + 1];
			const az = normals[f + 2];
			let x = 0;
			let y = 0;
			let z = 0;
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
