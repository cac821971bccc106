// Flat text geometry: each distinct glyph's outline triangulated once per font
// (three.js's ShapePath → Shapes → ShapeGeometry, in font units), then every
// placed glyph copied into one BufferGeometry at its place from the layout.
// X3D text is planar: the triangles lie in z = 0 facing +z.
import { BufferAttribute, BufferGeometry, ShapeGeometry, ShapePath } from 'three';

/**
 * Curves are flattened to within this fraction of an em of the true outline (a
 * pixel for text 1000 pixels high): segments per curve from its curvature, so
 * the many short quadratics of a TrueType glyph cost few triangles.
 */
const FLATNESS = 1 / 1000;

/** glyphs object of a font → Map(char → { position: Float32Array (x, y in font units), index: Uint32Array } | null). */
const triangulated = new WeakMap();

/** A glyph's triangles in font units, or null for an empty glyph (space). */
function glyphTriangles(font, char) {
	let byChar = triangulated.get(font.glyphs);
	if (!byChar) triangulated.set(font.glyphs, (byChar = new Map()));
	if (byChar.has(char)) return byChar.get(char);
	const glyph = font.glyphs[char];
	let result = null;
	if (glyph?.o) {
		const shapes = outlinePath(glyph.o, font.resolution * FLATNESS).toShapes();
		if (shapes.length) {
			const shape = new ShapeGeometry(shapes, 1); // straight segments only
			const source = shape.attributes.position.array;
			const position = new Float32Array((source.length / 3) * 2);
			for (let i = 0, j = 0; i < source.length; i += 3, j += 2) {
				position[j] = source[i];
				position[j + 1] = source[i + 1];
			}
			const index = shape.index ? Uint32Array.from(shape.index.array) : null;
			shape.dispose();
			if (index?.length) result = { position, index };
		}
	}
	byChar.set(char, result);
	return result;
}

/**
 * A typeface outline string (`m x y`, `l x y`, `q x y cx cy`, `b x y c1x c1y c2x c2y`)
 * as a ShapePath of straight segments, curves flattened to within `tolerance`.
 */
function outlinePath(outline, tolerance) {
	const path = new ShapePath();
	const v = outline.split(' ');
	let x0 = 0;
	let y0 = 0;
	for (let i = 0; i < v.length;) {
		const op = v[i++];
		if (op === 'm' || op === 'l') {
			x0 = +v[i++];
			y0 = +v[i++];
			if (op === 'm') path.moveTo(x0, y0);
			else path.lineTo(x0, y0);
		} else if (op === 'q') {
			const x = +v[i++];
			const y = +v[i++];
			const cx = +v[i++];
			const cy = +v[i++];
			// Chord error of n equal steps of a quadratic: |P0 − 2P1 + P2| / (4n²).
			const n = Math.min(
				16,
				Math.ceil(Math.sqrt(Math.hypot(x0 - 2 * cx + x, y0 - 2 * cy + y) / (4 * tolerance))),
			);
			for (let s = 1; s <= n; s++) {
				const t = s / n;
				const a = (1 - t) * (1 - t);
				const b = 2 * (1 - t) * t;
				const c = t * t;
				path.lineTo(a * x0 + b * cx + c * x, a * y0 + b * cy + c * y);
			}
			x0 = x;
			y0 = y;
		} else if (op === 'b') {
			const x = +v[i++];
			const y = +v[i++];
			const c1x = +v[i++];
			const c1y = +v[i++];
			const c2x = +v[i++];
			const c2y = +v[i++];
			// A bound of a cubic's chord error: (3/4)·max|second differences| / n².
			const d = Math.max(
				Math.hypot(x0 - 2 * c1x + c2x, y0 - 2 * c1y + c2y),
				Math.hypot(c1x - 2 * c2x + x, c1y - 2 * c2y + y),
			);
			const n = Math.min(24, Math.ceil(Math.sqrt((0.75 * d) / tolerance)));
			for (let s = 1; s <= n; s++) {
				const t = s / n;
				const u = 1 - t;
				path.lineTo(
					u * u * u * x0 + 3 * u * u * t * c1x + 3 * u * t * t * c2x + t * t * t * x,
					u * u * u * y0 + 3 * u * u * t * c1y + 3 * u * t * t * c2y + t * t * t * y,
				);
			}
			x0 = x;
			y0 = y;
		} // else: empty tokens (double or trailing spaces)
	}
	return path;
}

/** What textGeometry returns when a vertex or texture coordinate does not fit in a float. */
export const BEYOND_SINGLE_PRECISION = 'beyond single precision';

function allFinite(values) {
	for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) return false;
	return true;
}

/**
 * One BufferGeometry of all placed glyphs (position, normal +z, uv = position / size:
 * one texture repeat per em from the text's origin), or null when nothing is drawn.
 * @param {ReturnType<typeof import('./layout.js').layoutText>} layout
 * @param {import('./fonts.js').Face} face
 * @param {number} size  FontStyle's size, for texture coordinates
 * @returns {BufferGeometry | null | typeof BEYOND_SINGLE_PRECISION}
 */
export function textGeometry(layout, face, size) {
	const parts = [];
	let vertices = 0;
	let indices = 0;
	for (const placed of layout.glyphs) {
		const triangles = glyphTriangles(face.data, placed.char);
		if (!triangles) continue;
		parts.push([placed, triangles]);
		vertices += triangles.position.length / 2;
		indices += triangles.index.length;
	}
	if (indices === 0) return null;
	const position = new Float32Array(vertices * 3);
	const normal = new Float32Array(vertices * 3);
	const uv = new Float32Array(vertices * 2);
	const index = vertices > 65535 ? new Uint32Array(indices) : new Uint16Array(indices);
	const shear = face.shear;
	let v = 0;
	let n = 0;
	for (const [{ x, y, scaleX, scaleY }, triangles] of parts) {
		const base = v;
		const p = triangles.position;
		for (let i = 0; i < p.length; i += 2, v++) {
			const px = x + (p[i] + shear * p[i + 1]) * scaleX;
			const py = y + p[i + 1] * scaleY;
			position[v * 3] = px;
			position[v * 3 + 1] = py;
			normal[v * 3 + 2] = 1;
			uv[v * 2] = px / size;
			uv[v * 2 + 1] = py / size;
		}
		for (const i of triangles.index) index[n++] = base + i;
	}
	if (!allFinite(position) || !allFinite(uv)) return BEYOND_SINGLE_PRECISION;
	const geometry = new BufferGeometry();
	geometry.setAttribute('position', new BufferAttribute(position, 3));
	geometry.setAttribute('normal', new BufferAttribute(normal, 3));
	geometry.setAttribute('uv', new BufferAttribute(uv, 2));
	geometry.setIndex(new BufferAttribute(index, 1));
	geometry.computeBoundingBox();
	geometry.computeBoundingSphere();
	return geometry;
}
