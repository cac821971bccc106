// Normals of a BinaryGeometry in the geometry's quantized space. The
// dequantisation is the object's matrix (a scale by `scale`), and three.js
// turns normals by the inverse transpose of that matrix; a normal n of the
// decoded geometry must therefore be given as scale ⊙ n (renormalized). When
// the scale is uniform that is n itself and the file's normals upload as they
// are; otherwise, and for spherical normals, they are rewritten here once.
import { BufferAttribute } from 'three';

/**
 * @typedef {object} NormalSource
 * @property {'vector' | 'angles' | 'packed'} kind  xyz; (θ, φ) as two components; (θ, φ) bytes packed in position.w
 * @property {ArrayLike<number>} array
 * @property {{ offset: number, stride: number }} layout  in values; for 'packed', offset is the position's
 * @property {import('./types.js').BinaryType} type
 */

/**
 * @param {NormalSource} source
 * @param {number[]} scale  the object's scale per axis
 * @param {number} count  vertices
 * @returns {BufferAttribute}
 */
export function quantizedSpaceNormals(source, scale, count) {
	const { kind, array, type } = source;
	const { offset, stride } = source.layout;
	// Rewritten normals need more precision than they had: after the inverse
	// transpose an error on a short axis grows by the ratio of the scale's axes.
	// Int16 up to a ratio of 256 (errors below 1/128), else, and for float input, Float32.
	const ratio = Math.max(...scale) / Math.min(...scale);
	const OutArray = (kind === 'vector' && type.float) || ratio > 256 ? Float32Array : Int16Array;
	const out = new OutArray(count * 3);
	const write = encoder(out, scale);
	const n = [0, 0, 0];
	if (kind === 'packed') {
		const table = !type.float && type.bytes <= 2 ? packedTable(type, OutArray, scale) : null;
		for (let i = 0, j = offset + 3; i < count; i++, j += stride) {
			const w = array[j];
			if (table) {
				const t = (w - type.min) * 3;
				out[i * 3] = table[t];
				out[i * 3 + 1] = table[t + 1];
				out[i * 3 + 2] = table[t + 2];
			} else {
				fromPacked(w, n);
				write(i * 3, n);
			}
		}
	} else {
		const toUnit = 1 / type.precisionMax;
		for (let i = 0, j = offset; i < count; i++, j += stride) {
			if (kind === 'angles') fromAngles(array[j] * toUnit, array[j + 1] * toUnit, n);
			else {
				n[0] = array[j] * toUnit;
				n[1] = array[j + 1] * toUnit;
				n[2] = array[j + 2] * toUnit;
			}
			write(i * 3, n);
		}
	}
	return new BufferAttribute(out, 3, OutArray !== Float32Array);
}

/** Writes scale ⊙ n, made unit length, into `out` at `at` (as normalized integers for integer arrays). */
function encoder(out, scale) {
	const range = out instanceof Int16Array ? 32767 : 0;
	return (at, n) => {
		const x = scale[0] * n[0];
		const y = scale[1] * n[1];
		const z = scale[2] * n[2];
		const length = Math.hypot(x, y, z);
		const k = length > 0 ? 1 / length : 0;
		if (range) {
			out[at] = Math.round(x * k * range);
			out[at + 1] = Math.round(y * k * range);
			out[at + 2] = Math.round(z * k * range);
		} else {
			out[at] = x * k;
			out[at + 1] = y * k;
			out[at + 2] = z * k;
		}
	};
}

/** Every value an 8- or 16-bit w can take, encoded once: a lookup instead of trigonometry per point. */
function packedTable(type, OutArray, scale) {
	const size = 2 ** (8 * type.bytes);
	const table = new OutArray(size * 3);
	const write = encoder(table, scale);
	const n = [0, 0, 0];
	for (let v = 0; v < size; v++) {
		fromPacked(type.min + v, n);
		write(v * 3, n);
	}
	return table;
}

/**
 * X3DOM's shader: θ and φ are the high and low byte of position.w,
 * θ = π·floor(w/256)/255, φ = π·(2·(w mod 256)/255 − 1).
 */
function fromPacked(w, n) {
	const high = Math.floor(w / 256);
	fromAngles(high / 255, (w - 256 * high) / 255, n);
}

/** θ = π·u, φ = π·(2v − 1); n = (sin θ cos φ, sin θ sin φ, cos θ). */
function fromAngles(u, v, n) {
	const theta = Math.PI * u;
	const phi = Math.PI * (v * 2 - 1);
	const s = Math.sin(theta);
	n[0] = s * Math.cos(phi);
	n[1] = s * Math.sin(phi);
	n[2] = Math.cos(theta);
}
