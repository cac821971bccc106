// Memory a worker reuses from one task to the next, allocated once at the
// largest size a task needed instead of once per task (each fresh allocation
// is zeroed and page-faulted in by the kernel, then collected): the normals
// of a node (everything else of a task lies in the kernels' memory,
// kernels.js).

const buffers = new Map();

/**
 * A `Type` array of `length` elements over memory kept under `name`: valid until the next call
 * with the same name, its contents left from the last use (not zeroed).
 * @template T
 * @param {string} name
 * @param {{ new (buffer: ArrayBuffer, offset: number, length: number): T, BYTES_PER_ELEMENT: number }} Type
 * @param {number} length
 * @returns {T}
 */
export function scratch(name, Type, length) {
	const bytes = length * Type.BYTES_PER_ELEMENT;
	let buffer = buffers.get(name);
	if (!buffer || buffer.byteLength < bytes) {
		buffer = new ArrayBuffer(
			Math.max(bytes, Math.ceil(((buffer?.byteLength ?? 0) * 1.25) / 8) * 8),
		);
		buffers.set(name, buffer);
	}
	return new Type(buffer, 0, length);
}
