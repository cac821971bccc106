// IndexedFaceSet (19775-1, 13.3.6): polygons of coordIndex, -1 separated (the
// last one may end without -1), triangulated (fans for convex polygons, Earcut
// on the best-fit plane otherwise, whatever `convex` says: a polygon declared
// convex that is not is still cut right).
//
// Attributes: normals per vertex (normalIndex, or coordIndex when empty) or per
// face (normalIndex per face, or face order); without a Normal, generated from
// creaseAngle (flat, per face, when normalPerVertex is FALSE). Colours likewise
// with colorIndex / colorPerVertex. Texture coordinates per vertex
// (texCoordIndex, or coordIndex); without texCoord, X3D's default mapping over
// the bounding box. Faces are numbered by their order in
// coordIndex (every non-empty run, also the ones left out).
//
// Problems: polygons of fewer than 3 vertices are skipped; an index out of
// range (any of the four index fields) leaves its polygon out; one warning
// each, naming the field, the first bad index, its position and the limit.
import IndexedFaceSetType from '../../../core/nodes/Geometry3D/IndexedFaceSet.js';
import {
	readColors,
	requireCoordinates,
	readNormals,
	readTexCoords,
} from '../../geometry/attributes.js';
import { IndexProblems, plural } from '../../geometry/indexed.js';
import { defaultTexCoords, facesPart } from '../../geometry/mesh.js';
import { propertyCount, warnUnsupportedFields } from '../../geometry/properties.js';

async function geometry(node, context) {
	const f = node.fields;
	const coords = requireCoordinates(node, context);
	if (!coords) return null;
	warnUnsupportedFields(node, context);
	const coordIndex = f.coordIndex;
	if (coords.count === 0 || coordIndex.length === 0) return null;

	const normals = propertyCount(readNormals(node, context), node, context, 'normal', 'normals');
	const colors = propertyCount(readColors(node, context), node, context, 'color', 'colours');
	const texCoords = propertyCount(
		readTexCoords(node, context),
		node,
		context,
		'texCoord',
		'texture coordinates',
	);

	// The other index fields to check and expand, one per property present.
	const checks = [];
	if (normals)
		checks.push(source('normalIndex', f.normalIndex, f.normalPerVertex, normals.count, 'normals'));
	if (colors)
		checks.push(source('colorIndex', f.colorIndex, f.colorPerVertex, colors.count, 'colours'));
	if (texCoords)
		checks.push(
			source('texCoordIndex', f.texCoordIndex, true, texCoords.count, 'texture coordinates'),
		);

	const faces = polygons(node, context, coords.count, checks);
	if (!faces) return null;
	const { cornerCoord, cornerIndex, faceStart } = faces;
	const byField = (name) => {
		const s = checks.findIndex((check) => check.field === name);
		return s < 0 ? null : cornerIndex[s];
	};
	const uv = texCoords
		? { values: texCoords.uvs, index: byField('texCoordIndex') }
		: { values: defaultTexCoords(coords.positions), index: cornerCoord };
	return facesPart(node, context, {
		coords,
		cornerCoord,
		faceStart,
		ccw: f.ccw,
		solid: f.solid,
		// Generated normals per face when normalPerVertex is FALSE, whatever the crease angle.
		creaseAngle: f.normalPerVertex ? f.creaseAngle : 0,
		normal: normals ? { values: normals.normals, index: byField('normalIndex') } : null,
		color: colors
			? { values: colors.colors, components: colors.components, index: byField('colorIndex') }
			: null,
		uv,
	});
}

/**
 * The polygons of coordIndex kept: each corner's coordinate and, per property in
 * `checks`, its index; where each polygon starts. Polygons of fewer than 3 vertices
 * and those with a bad index are reported.
 */
function polygons(node, context, coordCount, checks) {
	const coordIndex = node.fields.coordIndex;
	const length = coordIndex.length;
	const cornerCoord = new Int32Array(length);
	const cornerIndex = checks.map(() => new Int32Array(length));
	// Every polygon kept has 3 corners or more: at most length / 3 of them.
	const faceStart = new Int32Array(Math.floor(length / 3) + 2);
	let kept = 0;
	const problems = new IndexProblems(context, node, 'polygon');
	let corners = 0;
	let face = 0;
	let degenerate = 0;
	let firstDegenerate = -1;
	let start = 0;
	for (let k = 0; k <= length; k++) {
		if (k < length && coordIndex[k] >= 0) continue;
		const end = k; // a polygon of coordIndex[start .. end)
		const n = end - start;
		if (n > 0) {
			if (n < 3) {
				degenerate++;
				if (firstDegenerate < 0) firstDegenerate = start;
			} else if (checkFace(coordIndex, start, end, face, coordCount, checks, problems)) {
				for (let j = start; j < end; j++) cornerCoord[corners + j - start] = coordIndex[j];
				for (let s = 0; s < checks.length; s++) {
					const check = checks[s];
					const out = cornerIndex[s];
					if (!check.perVertex)
						out.fill(check.indices.length ? check.indices[face] : face, corners, corners + n);
					else if (check.indices.length) out.set(check.indices.subarray(start, end), corners);
					else out.set(coordIndex.subarray(start, end), corners);
				}
				corners += n;
				faceStart[++kept] = corners;
			} else {
				problems.leftOut++;
			}
			face++;
		}
		start = k + 1;
	}
	if (degenerate > 0) {
		context.warn(
			node,
			`${plural(degenerate, 'polygon')} of fewer than 3 vertices skipped (the first at position ${firstDegenerate})`,
			{ field: 'coordIndex' },
		);
	}
	problems.report(kept);
	if (kept === 0) return null;
	const used = (array) => array.subarray(0, corners);
	return {
		cornerCoord: used(cornerCoord),
		cornerIndex: cornerIndex.map(used),
		faceStart: faceStart.subarray(0, kept + 1),
	};
}

function source(field, indices, perVertex, count, what) {
	return { field, property: field.replace('Index', ''), indices, perVertex, count, what };
}

/** Every index of face `face` (coordIndex[start .. end)) in range? Problems are noted. */
function checkFace(coordIndex, start, end, face, coordCount, checks, problems) {
	let ok = true;
	for (let j = start; j < end; j++) {
		if (coordIndex[j] >= coordCount) {
			problems.badIndex('coordIndex', coordIndex, j, coordCount, 'coordinates');
			ok = false;
		}
	}
	for (const check of checks) {
		const { indices, count } = check;
		if (!check.perVertex) {
			// One index per face: colorIndex[face], or the face number itself.
			if (indices.length === 0) {
				if (face >= count) {
					problems.note(
						check.property,
						() =>
							`${count} ${check.what} for more faces (one per face, in order; ${check.field} is empty)`,
					);
					ok = false;
				}
			} else if (face >= indices.length || indices[face] < 0 || indices[face] >= count) {
				problems.badIndex(check.field, indices, face, count, check.what);
				ok = false;
			}
			continue;
		}
		if (indices.length === 0) {
			// Per vertex by coordIndex: the coordinate's value must exist too.
			for (let j = start; j < end; j++) {
				if (coordIndex[j] >= count) {
					const value = coordIndex[j];
					problems.note(
						check.property,
						() =>
							`${count} ${check.what} for coordIndex ${value} at position ${j} (${check.field} is empty, so coordIndex indexes them)`,
					);
					ok = false;
				}
			}
			continue;
		}
		for (let j = start; j < end; j++) {
			if (j >= indices.length || indices[j] < 0 || indices[j] >= count) {
				problems.badIndex(check.field, indices, j, count, check.what);
				ok = false;
			}
		}
	}
	return ok;
}

export default { type: IndexedFaceSetType, geometry };
