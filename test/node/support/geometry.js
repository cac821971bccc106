// Helpers of the geometry tests: load X3D through the real loader and read the
// drawn geometry back as plain triangles and segments.
import { X3DLoader } from '@pointprops/x3d-loader';

/** Parses an X3D document (or just Scene content) with the full loader. */
export async function load(x3d, options = {}) {
	const text = /<x3d[\s>]/i.test(x3d) ? x3d : `<X3D version="4.0"><Scene>${x3d}</Scene></X3D>`;
	const loader = new X3DLoader();
	if (options.loaderOptions) loader.setOptions(options.loaderOptions);
	return loader.parse(text, '', 'test.x3d');
}

/** The drawn objects (Mesh, LineSegments, Points) of a result, in scene order. */
export function drawables(result) {
	const found = [];
	result.scene.traverse((o) => (o.isMesh || o.isLine || o.isPoints) && found.push(o));
	return found;
}

/** The one Mesh of a scene of one Shape. */
export async function loadMesh(x3d) {
	const result = await load(x3d);
	const meshes = drawables(result).filter((o) => o.isMesh);
	return { result, mesh: meshes[0], geometry: meshes[0]?.geometry, meshes };
}

const attributeAt = (attribute, i) => {
	if (!attribute) return undefined;
	const out = [];
	for (let k = 0; k < attribute.itemSize; k++)
		out.push(attribute.array[i * attribute.itemSize + k]);
	return out;
};

/** Vertex index list of an indexed or non-indexed geometry. */
export function vertexOrder(geometry) {
	if (geometry.index) return Array.from(geometry.index.array);
	return Array.from({ length: geometry.attributes.position.count }, (_, i) => i);
}

/**
 * Triangles as { p: [a, b, c], n: [na, nb, nc], color, uv, normal (geometric, from the winding), centroid }.
 */
export function triangles(geometry) {
	const order = vertexOrder(geometry);
	const { position, normal, color, uv } = geometry.attributes;
	const out = [];
	for (let t = 0; t < order.length; t += 3) {
		const ids = [order[t], order[t + 1], order[t + 2]];
		const p = ids.map((i) => attributeAt(position, i));
		const e1 = sub(p[1], p[0]);
		const e2 = sub(p[2], p[0]);
		const geometric = cross(e1, e2);
		out.push({
			ids,
			p,
			n: normal ? ids.map((i) => attributeAt(normal, i)) : undefined,
			color: color ? ids.map((i) => attributeAt(color, i)) : undefined,
			uv: uv ? ids.map((i) => attributeAt(uv, i)) : undefined,
			area: length(geometric) / 2,
			normal: normalize(geometric),
			centroid: [0, 1, 2].map((k) => (p[0][k] + p[1][k] + p[2][k]) / 3),
		});
	}
	return out;
}

/** Line segments as [[x, y, z], [x, y, z]] pairs, with colours when present. */
export function segments(geometry) {
	const order = vertexOrder(geometry);
	const { position, color } = geometry.attributes;
	const out = [];
	for (let s = 0; s < order.length; s += 2) {
		const ids = [order[s], order[s + 1]];
		out.push({
			p: ids.map((i) => attributeAt(position, i)),
			color: color ? ids.map((i) => attributeAt(color, i)) : undefined,
		});
	}
	return out;
}

export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [
	a[1] * b[2] - a[2] * b[1],
	a[2] * b[0] - a[0] * b[2],
	a[0] * b[1] - a[1] * b[0],
];
export const length = (a) => Math.hypot(a[0], a[1], a[2]);
export const normalize = (a) => {
	const l = length(a);
	return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
};

/** sRGB → linear, as the loader converts X3D colours. */
export const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/** Messages of the warnings, formatted (`test.x3d:line:column: Node (path) field f: message`). */
export const messages = (result) => result.warnings.map(String);

/** Is point [x, y] inside the polygon [[x, y]…] (even–odd)? */
export function insidePolygon([x, y], polygon) {
	let inside = false;
	for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
		const [xi, yi] = polygon[i];
		const [xj, yj] = polygon[j];
		if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
	}
	return inside;
}
