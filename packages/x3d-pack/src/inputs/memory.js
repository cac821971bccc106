// Points already in memory (typed arrays), as an input like the files.
import { ARRAY_TYPES } from '../columns.js';

const TYPE_OF = new Map(Object.entries(ARRAY_TYPES).map(([name, T]) => [T, name]));

/**
 * @param {{ positions: Float64Array | Float32Array | number[], colors?: Uint8Array | Uint16Array,
 *   normals?: Float32Array, attributes?: Record<string, ArrayLike<number> | { array: ArrayLike<number>, components?: number }>,
 *   crs?: { wkt?: string, geoKeys?: number[] } }} points
 * @param {{ chunkPoints?: number }} [options]
 */
export function openMemory(points, { chunkPoints = 1_000_000 } = {}) {
	const fail = (message) => {
		throw new TypeError(`x3d-pack: ${message}`);
	};
	const { positions, colors, normals, attributes = {} } = points ?? {};
	if (!positions || positions.length % 3 !== 0) fail('positions must be an array of x y z triples');
	const count = positions.length / 3;
	if (count === 0) fail('no points (positions is empty)');
	if (colors && colors.length !== count * 3)
		fail(`colors has ${colors.length} values, ${count * 3} expected (r g b per point)`);
	if (normals && normals.length !== count * 3)
		fail(`normals has ${normals.length} values, ${count * 3} expected`);
	const specs = Object.entries(attributes).map(([name, value]) => {
		const array = ArrayBuffer.isView(value) ? value : value.array;
		const type = TYPE_OF.get(array?.constructor);
		if (!type)
			fail(
				`attribute '${name}' must be a typed array (Int8 … Float64), not ${array?.constructor?.name}`,
			);
		const components = ArrayBuffer.isView(value) ? array.length / count : (value.components ?? 1);
		if (
			!Number.isInteger(components) ||
			components < 1 ||
			components > 4 ||
			array.length !== count * components
		)
			fail(
				`attribute '${name}' has ${array.length} values for ${count} points (1–4 per point expected)`,
			);
		return { name, type, components, array };
	});
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (let i = 0; i < count; i++)
		for (let k = 0; k < 3; k++) {
			const v = positions[i * 3 + k];
			if (!Number.isFinite(v)) fail(`point ${i} has a non-finite coordinate (${v})`);
			if (v < min[k]) min[k] = v;
			if (v > max[k]) max[k] = v;
		}
	const chunks = [];
	for (let first = 0; first < count; first += chunkPoints) {
		const n = Math.min(chunkPoints, count - first);
		const arrays = { position: Float64Array.from(positions.slice(first * 3, (first + n) * 3)) };
		if (colors) arrays.color = Uint16Array.from(colors.slice(first * 3, (first + n) * 3));
		if (normals) arrays.normal = Float32Array.from(normals.slice(first * 3, (first + n) * 3));
		for (const a of specs)
			arrays[`a:${a.name}`] = a.array.slice(first * a.components, (first + n) * a.components);
		chunks.push({ first, count: n, columns: { count: n, arrays } });
	}
	return {
		kind: 'memory',
		file: '(memory)',
		pointCount: count,
		bounds: { min, max },
		resolution: null,
		schema: {
			color: Boolean(colors),
			normal: Boolean(normals),
			attributes: specs.map(({ name, type, components }) => ({ name, type, components })),
		},
		crs: points.crs ?? {},
		notes: [],
		source: { kind: 'memory', file: '(memory)' },
		chunks,
	};
}
