// ElevationGrid (19775-1, 13.3.4): xDimension × zDimension heights on a grid in
// the xz plane, vertex (i, j) at (i·xSpacing, height[i + j·xDimension], j·zSpacing).
// Each grid square is a quad (two triangles), facing +Y when ccw is TRUE.
// Colours and normals per vertex, or per quad (colorPerVertex / normalPerVertex
// FALSE, quads in row order: i fastest); without a Normal, normals generated
// with creaseAngle (flat per quad when normalPerVertex is FALSE). Texture
// coordinates per vertex; without texCoord, S = i / (xDimension − 1) along +X
// and T = j / (zDimension − 1) along +Z.
// Too few heights: a warning, the missing ones are 0; extra heights are ignored.
import { limitOf } from '../../limits.js';
import ElevationGridType from '../../../core/nodes/Geometry3D/ElevationGrid.js';
import { facesPart } from '../../geometry/mesh.js';
import { warnUnsupportedFields, readFaceProperties } from '../../geometry/properties.js';

async function geometry(node, context) {
	const f = node.fields;
	warnUnsupportedFields(node, context);
	const nx = f.xDimension;
	const nz = f.zDimension;
	const heights = f.height;
	if (nx < 2 || nz < 2) {
		if (nx < 0 || nz < 0 || heights.length > 0)
			context.warn(
				node,
				`xDimension ${nx} × zDimension ${nz} makes no grid squares; nothing to draw`,
				{
					field: nx < 2 ? 'xDimension' : 'zDimension',
				},
			);
		return null;
	}
	const vertexCount = nx * nz;
	const maxVertices = limitOf(context.options, 'maxPrimitiveVertices');
	if (heights.length < vertexCount && vertexCount > maxVertices) {
		// Zeros for the missing heights, but not a grid of millions from a handful of values.
		context.warn(
			node,
			`${heights.length} heights for a ${nx} × ${nz} grid (${vertexCount}): too few for a grid of more than ${maxVertices} vertices (maxPrimitiveVertices); left out`,
			{ field: 'height' },
		);
		return null;
	}
	if (heights.length !== vertexCount) {
		context.warn(
			node,
			heights.length < vertexCount
				? `${heights.length} heights for a ${nx} × ${nz} grid (${vertexCount}); the missing ones are 0`
				: `${heights.length} heights for a ${nx} × ${nz} grid (${vertexCount}); the extra ones are ignored`,
			{ field: 'height' },
		);
	}
	const quads = (nx - 1) * (nz - 1);
	const positions = new Float32Array(vertexCount * 3);
	for (let j = 0, v = 0; j < nz; j++) {
		for (let i = 0; i < nx; i++, v++) {
			positions[v * 3] = i * f.xSpacing;
			positions[v * 3 + 1] = v < heights.length ? heights[v] : 0;
			positions[v * 3 + 2] = j * f.zSpacing;
		}
	}
	// Quad (i, j): (i, j), (i, j+1), (i+1, j+1), (i+1, j), counterclockwise seen from +Y.
	const cornerCoord = new Int32Array(quads * 4);
	const cornerQuad = new Int32Array(quads * 4);
	const faceStart = new Int32Array(quads + 1);
	for (let j = 0, q = 0; j < nz - 1; j++) {
		for (let i = 0; i < nx - 1; i++, q++) {
			const v = i + j * nx;
			const c = q * 4;
			cornerCoord[c] = v;
			cornerCoord[c + 1] = v + nx;
			cornerCoord[c + 2] = v + nx + 1;
			cornerCoord[c + 3] = v + 1;
			cornerQuad.fill(q, c, c + 4);
			faceStart[q + 1] = c + 4;
		}
	}
	const perCorner = (perVertex) => (perVertex ? cornerCoord : cornerQuad);
	const { normals, colors, texCoords } = readFaceProperties(node, context, (perVertex) =>
		perVertex ? { count: vertexCount, of: 'vertices' } : { count: quads, of: 'grid squares' },
	);
	let uvValues = texCoords?.uvs;
	if (!uvValues) {
		uvValues = new Float32Array(vertexCount * 2);
		for (let j = 0, v = 0; j < nz; j++) {
			for (let i = 0; i < nx; i++, v++) {
				uvValues[v * 2] = i / (nx - 1);
				uvValues[v * 2 + 1] = j / (nz - 1);
			}
		}
	}
	return facesPart(node, context, {
		coords: { positions, count: vertexCount, matrix: null },
		cornerCoord,
		faceStart,
		ccw: f.ccw,
		solid: f.solid,
		creaseAngle: f.normalPerVertex ? f.creaseAngle : 0,
		assumeConvex: true,
		unit: 'grid square',
		normal: normals ? { values: normals.normals, index: perCorner(f.normalPerVertex) } : null,
		color: colors
			? { values: colors.colors, components: colors.components, index: perCorner(f.colorPerVertex) }
			: null,
		uv: { values: uvValues, index: cornerCoord },
	});
}

export default { type: ElevationGridType, geometry };
