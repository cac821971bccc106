// Per-corner attributes → an indexed BufferGeometry. X3D indexes positions,
// normals, colours and texture coordinates separately (coordIndex, normalIndex,
// colorIndex, texCoordIndex, per vertex or per face); a GPU vertex is one
// combination of them. Corners are grouped by coordinate and, within a group,
// corners with the same normal, colour and texture coordinate share a vertex.
import { BufferAttribute, BufferGeometry, Float32BufferAttribute } from 'three';

/** Vertices compared with each new corner of a coordinate: bounds the work at hub vertices of huge fans. */
const DEDUP_WINDOW = 16;

/**
 * @param {object} mesh
 * @param {ArrayLike<number>} mesh.positions  xyz per coordinate
 * @param {Int32Array} mesh.cornerCoord
 * @param {{ offsets: Int32Array, corners: Int32Array }} mesh.groups  corners by coordinate (normals.js)
 * @param {Int32Array} mesh.triangles  corner ids, three per triangle
 * @param {Float32Array} mesh.normals  xyz per corner
 * @param {{ values: ArrayLike<number>, components: number, index: Int32Array } | null} [mesh.color]  index: per corner
 * @param {{ values: ArrayLike<number>, index: Int32Array } | null} [mesh.uv]  index: per corner
 * @returns {BufferGeometry}
 */
export function buildIndexedGeometry({
	positions,
	cornerCoord,
	groups,
	triangles,
	normals,
	color,
	uv,
}) {
	const { offsets, corners } = groups;
	const coordCount = offsets.length - 1;
	const cornerCount = cornerCoord.length;
	const cornerVertex = new Int32Array(cornerCount).fill(-1);
	const vertexCorner = new Int32Array(corners.length);
	const colorIndex = color?.index;
	const uvIndex = uv?.index;
	let vertexCount = 0;
	for (let v = 0; v < coordCount; v++) {
		const first = vertexCount;
		for (let k = offsets[v]; k < offsets[v + 1]; k++) {
			const c = corners[k];
			const nx = normals[c * 3];
			const ny = normals[c * 3 + 1];
			const nz = normals[c * 3 + 2];
			let found = -1;
			for (let u = Math.max(first, vertexCount - DEDUP_WINDOW); u < vertexCount; u++) {
				const r = vertexCorner[u];
				if (
					normals[r * 3] === nx &&
					normals[r * 3 + 1] === ny &&
					normals[r * 3 + 2] === nz &&
					(!colorIndex || colorIndex[r] === colorIndex[c]) &&
					(!uvIndex || uvIndex[r] === uvIndex[c])
				) {
					found = u;
					break;
				}
			}
			if (found < 0) {
				found = vertexCount++;
				vertexCorner[found] = c;
			}
			cornerVertex[c] = found;
		}
	}

	const position = new Float32Array(vertexCount * 3);
	const normal = new Float32Array(vertexCount * 3);
	for (let u = 0; u < vertexCount; u++) {
		const c = vertexCorner[u];
		const p = cornerCoord[c] * 3;
		position[u * 3] = positions[p];
		position[u * 3 + 1] = positions[p + 1];
		position[u * 3 + 2] = positions[p + 2];
		normal[u * 3] = normals[c * 3];
		normal[u * 3 + 1] = normals[c * 3 + 1];
		normal[u * 3 + 2] = normals[c * 3 + 2];
	}
	const geometry = new BufferGeometry();
	geometry.setAttribute('position', new Float32BufferAttribute(position, 3));
	geometry.setAttribute('normal', new Float32BufferAttribute(normal, 3));
	if (color) {
		const size = color.components;
		const values = color.values;
		const out = new Float32Array(vertexCount * size);
		for (let u = 0; u < vertexCount; u++) {
			const i = colorIndex[vertexCorner[u]] * size;
			for (let j = 0; j < size; j++) out[u * size + j] = values[i + j];
		}
		geometry.setAttribute('color', new Float32BufferAttribute(out, size));
	}
	if (uv) {
		const values = uv.values;
		const out = new Float32Array(vertexCount * 2);
		for (let u = 0; u < vertexCount; u++) {
			const i = uvIndex[vertexCorner[u]] * 2;
			out[u * 2] = values[i];
			out[u * 2 + 1] = values[i + 1];
		}
		geometry.setAttribute('uv', new Float32BufferAttribute(out, 2));
	}
	const index = indexArray(triangles.length, vertexCount);
	for (let t = 0; t < triangles.length; t++) index[t] = cornerVertex[triangles[t]];
	geometry.setIndex(new BufferAttribute(index, 1));
	return geometry;
}

/** An index array of `length` entries as compact as `vertexCount` allows. */
export function indexArray(length, vertexCount) {
	return vertexCount > 65535 ? new Uint32Array(length) : new Uint16Array(length);
}

/**
 * Collects index problems of one geometry node and reports each field once:
 * the first offending value, where it is, the limit, and how many polygons
 * (lines, triangles…) were left out for it.
 */
export class IndexProblems {
	/**
	 * @param {import('../BuildContext.js').BuildContext} context
	 * @param {import('../../core/node.js').X3DNode} node
	 * @param {string} unit  what is left out: 'polygon', 'polyline', 'triangle'…
	 */
	constructor(context, node, unit) {
		this.context = context;
		this.node = node;
		this.unit = unit;
		/** @type {Map<string, { describe: () => string, count: number }>} */
		this.fields = new Map();
		/** Units left out for bad indices (counted by the caller). */
		this.leftOut = 0;
	}

	/**
	 * One problem in `field`; `describe()` (called for the first one only) says what it is.
	 * @param {string} field
	 * @param {() => string} describe
	 */
	note(field, describe) {
		const entry = this.fields.get(field);
		if (entry) entry.count++;
		else this.fields.set(field, { describe, count: 1 });
	}

	/**
	 * An index value out of range, or missing (`value` undefined: the field is too short).
	 * @param {string} field  the index field
	 * @param {ArrayLike<number>} indices  its values
	 * @param {number} position
	 * @param {number} limit  how many values there are to index
	 * @param {string} what  what they are ('coordinates', 'colours'…)
	 */
	badIndex(field, indices, position, limit, what) {
		this.note(field, () =>
			position >= indices.length
				? `no index at position ${position} (the field has ${indices.length})`
				: `index ${indices[position]} at position ${position} is out of range (${limit} ${what})`,
		);
	}

	/** Warns once per field. `kept`: how many units were kept. */
	report(kept) {
		for (const [field, entry] of this.fields) {
			const also = entry.count > 1 ? ` (and ${entry.count - 1} more)` : '';
			this.context.warn(
				this.node,
				`${entry.describe()}${also}; ${plural(this.leftOut, this.unit)} with bad indices left out, ${kept} kept`,
				{ field },
			);
		}
	}
}

export function plural(n, unit) {
	return `${n} ${unit}${n === 1 ? '' : 's'}`;
}
