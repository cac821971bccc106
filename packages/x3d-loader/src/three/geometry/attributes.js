// Reading the property nodes of a geometry (Coordinate, CoordinateDouble,
// Color, ColorRGBA, Normal, TextureCoordinate) into arrays ready for three.js,
// with the checks every geometry node needs.
import { Box3, Matrix4, Sphere } from 'three';
import { linearColors } from '../color.js';
import { finiteBox } from './bounds.js';

/**
 * Coordinates of `node.fields.coord`. CoordinateDouble stays precise: its points
 * are stored relative to their bounding-box centre (computed in float64) and the
 * centre goes into `matrix`, which the Shape puts in the object's transform, so
 * three.js composes it with the camera in float64 on the CPU.
 * @returns {{ positions: Float32Array, count: number, matrix: Matrix4 | null, coordNode: object } | null}
 */
export function readCoordinates(node, context, field = 'coord') {
	const coordNode = node.fields[field];
	if (!coordNode) return null;
	if (coordNode.type !== 'Coordinate' && coordNode.type !== 'CoordinateDouble') {
		context.warn(coordNode, `${coordNode.type} cannot give coordinates to ${node.type}; left out`);
		return null;
	}
	const points = coordNode.fields.point;
	if (coordNode.type === 'Coordinate')
		return { positions: points, count: points.length / 3, matrix: null, coordNode };
	const center = finiteCenter(points);
	const positions = new Float32Array(points.length);
	for (let i = 0; i < points.length; i += 3) {
		positions[i] = points[i] - center[0];
		positions[i + 1] = points[i + 1] - center[1];
		positions[i + 2] = points[i + 2] - center[2];
	}
	const matrix = new Matrix4().makeTranslation(center[0], center[1], center[2]);
	return { positions, count: points.length / 3, matrix, coordNode };
}

/** readCoordinates for geometries that draw nothing without them: a warning when there are none. */
export function requireCoordinates(node, context) {
	const coords = readCoordinates(node, context);
	if (!coords) context.warn(node, 'no Coordinate; nothing to draw', { field: 'coord' });
	return coords;
}

/** Centre of the finite points' bounding box, in float64. */
function finiteCenter(points) {
	const { min, max } = finiteBox(points);
	if (min[0] === Infinity) return [0, 0, 0];
	return [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
}

/**
 * Colours of `node.fields.color` (Color or ColorRGBA): converted from sRGB to linear, or
 * with `space` 'srgb' as the file gives them (no copy), for large point clouds whose
 * shader decodes them instead of the CPU.
 * @param {'linear' | 'srgb'} [space]
 * @returns {{ colors: Float32Array, components: 3 | 4, count: number, colorNode: object } | null}
 */
export function readColors(node, context, space = 'linear') {
	const colorNode = node.fields.color;
	if (!colorNode) return null;
	if (colorNode.type !== 'Color' && colorNode.type !== 'ColorRGBA') {
		context.warn(colorNode, `${colorNode.type} cannot give colours to ${node.type}; left out`);
		return null;
	}
	const components = colorNode.type === 'ColorRGBA' ? 4 : 3;
	const values = colorNode.fields.color;
	return {
		colors: space === 'srgb' ? values : linearColors(values, components),
		components,
		count: values.length / components,
		colorNode,
	};
}

/** Normal vectors of `node.fields.normal`, or null. */
export function readNormals(node, context) {
	const normalNode = node.fields.normal;
	if (!normalNode) return null;
	if (normalNode.type !== 'Normal') {
		context.warn(normalNode, `${normalNode.type} cannot give normals to ${node.type}; left out`);
		return null;
	}
	const vectors = normalNode.fields.vector;
	return { normals: vectors, count: vectors.length / 3, normalNode };
}

/** Texture coordinates of `node.fields.texCoord`, or null. */
export function readTexCoords(node, context) {
	const texNode = node.fields.texCoord;
	if (!texNode) return null;
	if (texNode.type !== 'TextureCoordinate') {
		context.warn(texNode, `${texNode.type} is not supported as texture coordinates; left out`);
		return null;
	}
	const points = texNode.fields.point;
	return { uvs: points, count: points.length / 2, texNode };
}

/**
 * Sets geometry.boundingBox and boundingSphere from the finite positions only
 * (a NaN point must not make the bounds NaN and get the whole object culled).
 * Plain loops: this runs over every point of million-point clouds.
 */
export function setFiniteBounds(geometry, positions) {
	const { min, max } = finiteBox(positions);
	const [minX, minY, minZ] = min;
	const [maxX, maxY, maxZ] = max;
	const box = new Box3();
	const sphere = new Sphere();
	if (minX === Infinity) {
		sphere.makeEmpty();
	} else {
		box.min.set(minX, minY, minZ);
		box.max.set(maxX, maxY, maxZ);
		const cx = (minX + maxX) / 2;
		const cy = (minY + maxY) / 2;
		const cz = (minZ + maxZ) / 2;
		let maxSq = 0;
		for (let i = 0; i < positions.length; i += 3) {
			const dx = positions[i] - cx;
			const dy = positions[i + 1] - cy;
			const dz = positions[i + 2] - cz;
			const d = dx * dx + dy * dy + dz * dz;
			if (d > maxSq) maxSq = d; // NaN comparisons are false: non-finite points are skipped
		}
		sphere.center.set(cx, cy, cz);
		sphere.radius = Math.sqrt(maxSq);
	}
	geometry.boundingBox = box;
	geometry.boundingSphere = sphere;
}
