// The triangle sets of the Rendering component (19775-1, 11.4): TriangleSet,
// IndexedTriangleSet, TriangleStripSet, IndexedTriangleStripSet, TriangleFanSet,
// IndexedTriangleFanSet. Each node's module turns its index or count field into
// triangles (three coordinate indices each); the rest is shared:
//
// - Colours, normals and texture coordinates are indexed like the coordinates
//   ("applied in the same manner as the coord field"). With colorPerVertex
//   FALSE there is one colour per triangle, in triangle order, and likewise one
//   normal per triangle with normalPerVertex FALSE. 19775-1 says these nodes
//   ignore colorPerVertex; X3DOM and X_ITE colour per triangle all the same, and
//   files written for them count on it, so we do too.
// - Without a Normal: normalPerVertex TRUE averages the normals of all the
//   triangles that share a coordinate (smooth; in a TriangleSet no coordinate is
//   shared, so it stays faceted), FALSE gives each triangle its own (flat), as
//   the spec asks and X3DOM and X_ITE do.
// - Without texCoord: the default mapping over the bounding box (as IndexedFaceSet).
// - ccw FALSE flips the fronts; solid FALSE draws both sides.
// - Strips alternate their winding as OpenGL's (v0 v1 v2, v2 v1 v3, v2 v3 v4…),
//   fans turn around their first vertex (v0 v1 v2, v0 v2 v3…).
// - Strips and fans of fewer than 3 vertices, and leftover vertices, are warned
//   about and skipped; a triangle with an index out of range is left out.
import { requireCoordinates } from '../../geometry/attributes.js';
import { IndexProblems, plural } from '../../geometry/indexed.js';
import { defaultTexCoords, facesPart } from '../../geometry/mesh.js';
import { readFaceProperties, warnUnsupportedFields } from '../../geometry/properties.js';

/**
 * A handler for a triangle set node.
 * @param {import('../../../core/node.js').NodeType} type
 * @param {(node: object, coordCount: number, report: Report) => Int32Array} makeTriangles
 *   the coordinate indices of the node's triangles, three each, all in range
 */
export function triangleSetHandler(type, makeTriangles) {
	return {
		type,
		async geometry(node, context) {
			const coords = requireCoordinates(node, context);
			if (!coords) return null;
			warnUnsupportedFields(node, context);
			if (coords.count === 0) return null;
			const report = new Report(context, node);
			const cornerCoord = makeTriangles(node, coords.count, report);
			report.problems.report(cornerCoord.length / 3);
			if (cornerCoord.length === 0) return null;
			return triangleSetPart(node, context, coords, cornerCoord);
		},
	};
}

function triangleSetPart(node, context, coords, cornerCoord) {
	const f = node.fields;
	const triangleCount = cornerCoord.length / 3;
	const faceStart = new Int32Array(triangleCount + 1);
	for (let t = 0; t <= triangleCount; t++) faceStart[t] = t * 3;
	let cornerTriangle = null;
	const perTriangle = () => {
		if (!cornerTriangle) {
			cornerTriangle = new Int32Array(cornerCoord.length);
			for (let c = 0; c < cornerCoord.length; c++) cornerTriangle[c] = (c / 3) | 0;
		}
		return cornerTriangle;
	};
	let maxCoord = 0;
	for (let c = 0; c < cornerCoord.length; c++)
		if (cornerCoord[c] > maxCoord) maxCoord = cornerCoord[c];
	// A property per vertex needs a value for every coordinate used, per triangle one per triangle.
	const { normals, colors, texCoords } = readFaceProperties(node, context, (perVertex) =>
		perVertex
			? { count: maxCoord + 1, of: 'coordinates' }
			: { count: triangleCount, of: 'triangles (one per triangle)' },
	);
	return facesPart(node, context, {
		coords,
		cornerCoord,
		faceStart,
		ccw: f.ccw,
		solid: f.solid,
		creaseAngle: f.normalPerVertex ? Math.PI : 0,
		assumeConvex: true,
		unit: 'triangle',
		normal: normals
			? { values: normals.normals, index: f.normalPerVertex ? cornerCoord : perTriangle() }
			: null,
		color: colors
			? {
					values: colors.colors,
					components: colors.components,
					index: f.colorPerVertex ? cornerCoord : perTriangle(),
				}
			: null,
		uv: {
			values: texCoords ? texCoords.uvs : defaultTexCoords(coords.positions),
			index: cornerCoord,
		},
	});
}

/** What the triangle makers tell: index problems, and count problems as warnings. */
class Report {
	constructor(context, node) {
		this.context = context;
		this.node = node;
		this.problems = new IndexProblems(context, node, 'triangle');
	}

	warn(message, field) {
		this.context.warn(this.node, message, { field });
	}
}

/** Growable list of coordinate indices, three per triangle. */
class Triangles {
	constructor(capacity) {
		this.array = new Int32Array(Math.max(3, capacity * 3));
		this.length = 0;
	}

	push(a, b, c) {
		if (this.length + 3 > this.array.length) {
			const grown = new Int32Array(this.array.length * 2);
			grown.set(this.array);
			this.array = grown;
		}
		this.array[this.length++] = a;
		this.array[this.length++] = b;
		this.array[this.length++] = c;
	}

	done() {
		return this.array.subarray(0, this.length);
	}
}

/** TriangleSet: coordinates 3t, 3t+1, 3t+2 make triangle t. */
export function sequentialTriangles(node, coordCount, report) {
	const count = Math.floor(coordCount / 3);
	if (coordCount % 3 !== 0)
		report.warn(
			`${coordCount} coordinates are not a multiple of 3; the last ${coordCount % 3} ignored`,
			'coord',
		);
	const out = new Int32Array(count * 3);
	for (let i = 0; i < out.length; i++) out[i] = i;
	return out;
}

/** IndexedTriangleSet: index values 3t, 3t+1, 3t+2 make triangle t. */
export function indexedTriangles(node, coordCount, report) {
	const index = node.fields.index;
	const count = Math.floor(index.length / 3);
	if (index.length % 3 !== 0)
		report.warn(
			`${index.length} indices are not a multiple of 3; the last ${index.length % 3} ignored`,
			'index',
		);
	const out = new Triangles(count);
	for (let t = 0; t < count; t++) {
		const a = index[t * 3];
		const b = index[t * 3 + 1];
		const c = index[t * 3 + 2];
		if (inRange(index, t * 3, 3, coordCount, report)) out.push(a, b, c);
		else report.problems.leftOut++;
	}
	return out.done();
}

function inRange(index, start, n, coordCount, report) {
	let ok = true;
	for (let k = start; k < start + n; k++) {
		const v = index[k];
		if (v < 0 || v >= coordCount) {
			report.problems.badIndex('index', index, k, coordCount, 'coordinates');
			ok = false;
		}
	}
	return ok;
}

/**
 * Triangles of one strip or fan whose vertices are `vertex(0 .. n-1)` (coordinate indices).
 * Triangles with a coordinate out of range are left out (noted at `position(k)` of `field`).
 */
function stripOrFan(kind, n, vertex, out, coordCount, report, indices, position) {
	const bad = (k) => {
		const v = vertex(k);
		if (v >= 0 && v < coordCount) return false;
		report.problems.badIndex('index', indices, position(k), coordCount, 'coordinates');
		return true;
	};
	for (let k = 2; k < n; k++) {
		const fan = kind === 'fan';
		const i0 = fan ? 0 : k % 2 === 0 ? k - 2 : k - 1;
		const i1 = fan ? k - 1 : k % 2 === 0 ? k - 1 : k - 2;
		// All three checked, so that each bad index is reported.
		if (indices && [bad(i0), bad(i1), bad(k)].includes(true)) {
			report.problems.leftOut++;
			continue;
		}
		out.push(vertex(i0), vertex(i1), vertex(k));
	}
}

/** TriangleStripSet / TriangleFanSet: consecutive runs of the coordinates, `countField` vertices each. */
export function countedTriangles(kind, countField) {
	return (node, coordCount, report) => {
		const counts = node.fields[countField];
		const out = new Triangles(Math.max(0, coordCount - 2));
		let start = 0;
		let short = 0;
		for (let s = 0; s < counts.length; s++) {
			const n = counts[s];
			if (start + Math.max(0, n) > coordCount) {
				report.warn(
					`${kind} ${s} needs coordinates up to ${start + n}, there are ${coordCount}; it and the ${plural(counts.length - s - 1, kind)} after it left out`,
					countField,
				);
				break;
			}
			if (n < 3) short++;
			else stripOrFan(kind, n, (k) => start + k, out, coordCount, report, null, null);
			start += Math.max(0, n);
		}
		if (short > 0)
			report.warn(`${plural(short, kind)} of fewer than 3 vertices skipped`, countField);
		return out.done();
	};
}

/** IndexedTriangleStripSet / IndexedTriangleFanSet: runs of `index`, -1 separated. */
export function indexedRuns(kind) {
	return (node, coordCount, report) => {
		const index = node.fields.index;
		const out = new Triangles(Math.max(0, index.length - 2));
		let short = 0;
		let start = 0;
		for (let k = 0; k <= index.length; k++) {
			if (k < index.length && index[k] !== -1) continue;
			const n = k - start;
			if (n > 0 && n < 3) short++;
			else if (n >= 3) {
				const first = start;
				stripOrFan(
					kind,
					n,
					(j) => index[first + j],
					out,
					coordCount,
					report,
					index,
					(j) => first + j,
				);
			}
			start = k + 1;
		}
		if (short > 0) report.warn(`${plural(short, kind)} of fewer than 3 vertices skipped`, 'index');
		return out.done();
	};
}
