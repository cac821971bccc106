// From fetched buffers to three.js attributes, without converting what the GPU
// can read as it is: 8- and 16-bit integers become normalized attributes (WebGL
// divides by the same precisionMax X3DOM's shader does), Float32 stays, and one
// interleaved file becomes one InterleavedBuffer shared by its attributes.
import { BufferAttribute, InterleavedBuffer, InterleavedBufferAttribute } from 'three';
import { BinaryDataError } from './errors.js';
import { formatCount } from './types.js';
import { finiteBox } from '../../../geometry/bounds.js';

/**
 * A typed array over a whole fetched buffer, or over `block` of it.
 * @param {ArrayBuffer} buffer
 * @param {import('./types.js').BinaryType} type
 * @param {string} what  e.g. "coord 'a.bin'", for messages
 * @param {string} field
 * @param {{ offset: number, length: number }} [block]  in values
 */
export function typedView(buffer, type, what, field, block) {
	if (block && buffer.byteLength < (block.offset + block.length) * type.bytes)
		throw new BinaryDataError(
			`${what} has ${formatCount(buffer.byteLength)} bytes, fewer than the ${formatCount((block.offset + block.length) * type.bytes)} its ${formatCount(block.length)} ${type.name} values from value ${formatCount(block.offset)} need`,
			field,
		);
	if (!block && buffer.byteLength % type.bytes !== 0)
		throw new BinaryDataError(
			`${what} has ${formatCount(buffer.byteLength)} bytes, not a whole number of ${type.name} values (${type.bytes} bytes each)`,
			field,
		);
	const view = block
		? new type.ArrayType(buffer, block.offset * type.bytes, block.length)
		: new type.ArrayType(buffer);
	// Float buffers are drawn as they are: one NaN or infinity would reach the GPU and the bounds.
	if (type.float) {
		for (let i = 0; i < view.length; i++)
			if (!Number.isFinite(view[i]))
				throw new BinaryDataError(
					`${what} holds a value that is not finite (${view[i]}, value ${formatCount(i)})`,
					field,
				);
	}
	return view;
}

/**
 * Vertices an attribute of `used` components at `offset` every `stride` values finds in `length` values.
 */
export function vertexCountOf(length, { offset, stride, used }) {
	return length >= offset + used ? Math.floor((length - offset - used) / stride) + 1 : 0;
}

/**
 * Per-axis min and max of the x, y, z values of `count` vertices; float vertices
 * with a NaN or an infinity are skipped (the GPU does not draw them either).
 * @returns {{ min: number[], max: number[] }} min > max when no vertex counts
 */
export function componentBounds(array, { offset, stride }, count) {
	const float = array instanceof Float32Array || array instanceof Float64Array;
	return float
		? finiteBox(array, offset, stride, count)
		: integerBounds(array, offset, stride, count);
}

// One pass, the three axes together, so that the array is read once.
function integerBounds(array, offset, stride, count) {
	let x0 = Infinity;
	let y0 = Infinity;
	let z0 = Infinity;
	let x1 = -Infinity;
	let y1 = -Infinity;
	let z1 = -Infinity;
	const end = offset + count * stride;
	for (let j = offset; j < end; j += stride) {
		const x = array[j];
		const y = array[j + 1];
		const z = array[j + 2];
		if (x < x0) x0 = x;
		if (x > x1) x1 = x;
		if (y < y0) y0 = y;
		if (y > y1) y1 = y;
		if (z < z0) z0 = z;
		if (z > z1) z1 = z;
	}
	return { min: [x0, y0, z0], max: [x1, y1, z1] };
}

/** True when component `k` of some vertex is not 0. */
export function hasNonZero(array, { offset, stride }, count, k) {
	const end = offset + k + count * stride;
	for (let i = offset + k; i < end; i += stride) if (array[i] !== 0) return true;
	return false;
}

/** A copy of `array` with component `k` of every vertex set to 0. */
export function withZeroComponent(array, { offset, stride }, count, k) {
	const copy = array.slice();
	const end = offset + k + count * stride;
	for (let i = offset + k; i < end; i += stride) copy[i] = 0;
	return copy;
}

/**
 * A tight Float32 copy: (v − subtract[k]) · multiply per component.
 * For what the GPU cannot read as it is: Float64, and 32-bit integers (see types.js).
 */
export function floatCopy(array, { offset, stride }, count, itemSize, multiply = 1, subtract) {
	const out = new Float32Array(count * itemSize);
	for (let i = 0; i < count; i++) {
		const from = offset + i * stride;
		for (let k = 0; k < itemSize; k++)
			out[i * itemSize + k] = (array[from + k] - (subtract ? subtract[k] : 0)) * multiply;
	}
	return out;
}

/**
 * Makes attributes over typed arrays; views of one array with one stride share
 * one InterleavedBuffer, so three.js uploads it once.
 */
export class AttributeFactory {
	constructor() {
		/** @type {Map<ArrayLike<number>, Map<number, InterleavedBuffer>>} */
		this.interleaved = new Map();
	}

	/**
	 * @param {import('three').TypedArray} array
	 * @param {{ offset: number, stride: number }} layout  in values
	 * @param {number} itemSize
	 * @param {boolean} normalized
	 */
	attribute(array, { offset, stride }, itemSize, normalized) {
		if (offset === 0 && stride === itemSize && array.length % itemSize === 0)
			return new BufferAttribute(array, itemSize, normalized);
		let byStride = this.interleaved.get(array);
		if (!byStride) this.interleaved.set(array, (byStride = new Map()));
		let buffer = byStride.get(stride);
		if (!buffer) {
			buffer = new InterleavedBuffer(paddedTo(array, stride), stride);
			byStride.set(stride, buffer);
		}
		return new InterleavedBufferAttribute(buffer, itemSize, offset, normalized);
	}
}

// three.js counts an InterleavedBuffer's vertices as length / stride: a file whose
// last vertex has no trailing padding gets it, in a copy (rare).
function paddedTo(array, stride) {
	if (array.length % stride === 0) return array;
	const padded = new array.constructor(Math.ceil(array.length / stride) * stride);
	padded.set(array);
	return padded;
}
