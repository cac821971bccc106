// Copies of typed-array elements in a given order (out[j] = from[order[j]]),
// by element size rather than type: one loop per size keeps each loop
// monomorphic (V8 slows down many times over when one loop sees Uint8, Int16,
// Float64 … arrays), and 8-byte values are copied bit for bit as two 32-bit words.

const viewOf = (array, Type) =>
	new Type(array.buffer, array.byteOffset, (array.byteLength / Type.BYTES_PER_ELEMENT) | 0);

function gather1(from, to, order, c, at) {
	if (c === 1) for (let j = 0; j < order.length; j++) to[at + j] = from[order[j]];
	else if (c === 3)
		for (let j = 0; j < order.length; j++) {
			const i = order[j] * 3;
			const o = (at + j) * 3;
			to[o] = from[i];
			to[o + 1] = from[i + 1];
			to[o + 2] = from[i + 2];
		}
	else
		for (let j = 0; j < order.length; j++)
			for (let k = 0; k < c; k++) to[(at + j) * c + k] = from[order[j] * c + k];
}

function gather2(from, to, order, c, at) {
	if (c === 1) for (let j = 0; j < order.length; j++) to[at + j] = from[order[j]];
	else if (c === 3)
		for (let j = 0; j < order.length; j++) {
			const i = order[j] * 3;
			const o = (at + j) * 3;
			to[o] = from[i];
			to[o + 1] = from[i + 1];
			to[o + 2] = from[i + 2];
		}
	else
		for (let j = 0; j < order.length; j++)
			for (let k = 0; k < c; k++) to[(at + j) * c + k] = from[order[j] * c + k];
}

function gather4(from, to, order, c, at) {
	if (c === 1) for (let j = 0; j < order.length; j++) to[at + j] = from[order[j]];
	else if (c === 2)
		for (let j = 0; j < order.length; j++) {
			const i = order[j] * 2;
			const o = (at + j) * 2;
			to[o] = from[i];
			to[o + 1] = from[i + 1];
		}
	else if (c === 6)
		for (let j = 0; j < order.length; j++) {
			const i = order[j] * 6;
			const o = (at + j) * 6;
			to[o] = from[i];
			to[o + 1] = from[i + 1];
			to[o + 2] = from[i + 2];
			to[o + 3] = from[i + 3];
			to[o + 4] = from[i + 4];
			to[o + 5] = from[i + 5];
		}
	else
		for (let j = 0; j < order.length; j++)
			for (let k = 0; k < c; k++) to[(at + j) * c + k] = from[order[j] * c + k];
}

/**
 * to[(at + j)·c + k] = from[order[j]·c + k] for c = `components` values per point.
 * @param {ArrayBufferView} from
 * @param {ArrayBufferView} to  of the same element size
 * @param {Uint32Array} order
 * @param {number} components
 * @param {number} [at]  first point of `to` written
 */
export function gather(from, to, order, components, at = 0) {
	switch (from.BYTES_PER_ELEMENT) {
		case 1:
			return gather1(viewOf(from, Uint8Array), viewOf(to, Uint8Array), order, components, at);
		case 2:
			return gather2(viewOf(from, Uint16Array), viewOf(to, Uint16Array), order, components, at);
		case 4:
			return gather4(viewOf(from, Uint32Array), viewOf(to, Uint32Array), order, components, at);
		case 8:
			return gather4(viewOf(from, Uint32Array), viewOf(to, Uint32Array), order, components * 2, at);
		default:
			throw new Error(`gather: ${from.BYTES_PER_ELEMENT}-byte elements`);
	}
}
