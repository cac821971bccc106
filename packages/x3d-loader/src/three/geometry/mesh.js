// From polygons (runs of corners) with per-corner attribute indices to a
// triangles GeometryPart: face normals, triangulation, ccw, generated normals
// (crease angle), shared vertices. Used by IndexedFaceSet, ElevationGrid and
// the triangle sets.
import { limitOf } from '../limits.js';
import { creaseNormals, cornerFaces, cornersByCoord } from './normals.js';
import { faceNormals, triangulate } from './polygons.js';
import { buildIndexedGeometry, plural } from './indexed.js';
import { setFiniteBounds } from './attributes.js';
import { finiteBox } from './bounds.js';

/**
 * @param {import('../../core/node.js').X3DNode} node
 * @param {import('../BuildContext.js').BuildContext} context
 * @param {object} spec
 * @param {{ positions: ArrayLike<number>, count: number, matrix: import('three').Matrix4 | null }} spec.coords  from readCoordinates
 * @param {Int32Array} spec.cornerCoord  coordinate of each corner (all in range)
 * @param {Int32Array} spec.faceStart  faceCount + 1 entries: face f has corners faceStart[f] .. faceStart[f + 1]
 * @param {boolean} spec.ccw  false: the faces' fronts are their clockwise sides
 * @param {boolean} spec.solid
 * @param {number} [spec.creaseAngle]  for generated normals: 0 faceted, ≥ π smooth
 * @param {boolean} [spec.assumeConvex]  fans without the convexity test
 * @param {{ values: ArrayLike<number>, index: Int32Array } | null} [spec.normal]  given normals, index per corner
 * @param {{ values: ArrayLike<number>, components: number, index: Int32Array } | null} [spec.color]  linear colours, index per corner
 * @param {{ values: ArrayLike<number>, index: Int32Array } | null} [spec.uv]  index per corner
 * @param {string} [spec.unit]  what a face is called in warnings ('polygon', 'triangle', 'quad')
 * @returns {import('../BuildContext.js').GeometryPart | null}
 */
export function facesPart(node, context, spec) {
	const { coords, cornerCoord, faceStart } = spec;
	const unit = spec.unit ?? 'polygon';
	const positions = coords.positions;
	const faces = faceNormals(positions, cornerCoord, faceStart);
	if (faces.nonFinite > 0) {
		context.warn(
			node,
			`${plural(faces.nonFinite, unit)} with non-finite coordinates (NaN or infinite) left out`,
			{ field: 'coord' },
		);
	}
	const maxConcave = limitOf(context.options, 'maxConcavePolygonVertices');
	const { triangles, tooLarge } = triangulate(
		positions,
		cornerCoord,
		faceStart,
		faces.normals,
		faces.dead,
		{ flip: !spec.ccw, assumeConvex: spec.assumeConvex, maxConcave },
	);
	if (tooLarge > 0)
		context.warn(
			node,
			`${plural(tooLarge, 'concave polygon')} of more than ${maxConcave} vertices (maxConcavePolygonVertices) left out`,
			{ field: 'coordIndex' },
		);
	if (triangles.length === 0) return null;
	if (!spec.ccw) {
		const n = faces.normals;
		for (let i = 0; i < n.length; i++) n[i] = -n[i];
	}
	const cornerFace = cornerFaces(faceStart);
	const groups = cornersByCoord(cornerCoord, coords.count, cornerFace, faces.dead);
	let normals;
	if (spec.normal) {
		const { values, index } = spec.normal;
		normals = new Float32Array(cornerCoord.length * 3);
		for (let c = 0; c < cornerCoord.length; c++) {
			const i = index[c] * 3;
			normals[c * 3] = values[i];
			normals[c * 3 + 1] = values[i + 1];
			normals[c * 3 + 2] = values[i + 2];
		}
	} else {
		normals = creaseNormals(faces.normals, cornerFace, groups, spec.creaseAngle ?? 0);
	}
	const geometry = buildIndexedGeometry({
		positions,
		cornerCoord,
		groups,
		triangles,
		normals,
		color: spec.color ?? null,
		uv: spec.uv ?? null,
	});
	setFiniteBounds(geometry, geometry.attributes.position.array);
	/** @type {import('../../../types/index.js').GeometryPart} */
	const part = {
		geometry,
		primitive: 'triangles',
		normals: true,
		colorSpace: 'linear',
		solid: spec.solid !== false,
	};
	if (spec.color) {
		part.vertexColors = true;
		part.vertexAlpha = spec.color.components === 4;
	}
	if (coords.matrix) part.matrix = coords.matrix;
	return part;
}

/**
 * X3D's default texture coordinates (19775-1, 13.3.6 IndexedFaceSet): S along the
 * longest side of the bounding box, T along the second longest (ties: X, then Y,
 * then Z), S from 0 to 1 over its side, T from 0 to the ratio of its side to S's.
 * The box is that of the finite coordinates.
 * @param {ArrayLike<number>} positions
 * @returns {Float32Array}  st per coordinate
 */
export function defaultTexCoords(positions) {
	const { min, max } = finiteBox(positions);
	const out = new Float32Array((positions.length / 3) * 2);
	if (min[0] === Infinity) return out;
	const size = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
	// Stable sort keeps X before Y before Z on ties.
	const [s, t] = [0, 1, 2].sort((a, b) => size[b] - size[a]);
	const scale = size[s] > 0 ? 1 / size[s] : 0;
	const s0 = min[s];
	const t0 = min[t];
	for (let i = 0, j = 0; i < positions.length; i += 3, j += 2) {
		out[j] = (positions[i + s] - s0) * scale;
		out[j + 1] = (positions[i + t] - t0) * scale;
	}
	return out;
}
