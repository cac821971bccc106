// gzip: `compressed='true'` BinaryGeometry buffers (older X3DOM gunzipped them
// itself; 1.8.2+ dropped it) and gzipped scenes (.x3dz, .x3d.gz). Inflated with
// the platform's DecompressionStream (browsers, Node 18+), so no inflater ships
// with the loader, chunk by chunk so that a gzip bomb stops at its limit instead
// of filling memory.

const GZIP_MAGIC = [0x1f, 0x8b];

/** True when the bytes start a gzip stream. */
export function isGzip(buffer) {
	const bytes = ArrayBuffer.isView(buffer)
		? buffer
		: new Uint8Array(buffer, 0, Math.min(2, buffer.byteLength));
	return bytes[0] === GZIP_MAGIC[0] && bytes[1] === GZIP_MAGIC[1];
}

/**
 * Inflates a gzip stream, at most `maxBytes` and at most `maxRatio` times its
 * own size. Errors (corrupt or truncated data, a limit) are plain Errors with a
 * message for the caller to place.
 * @param {ArrayBuffer | Uint8Array} buffer
 * @param {{ maxBytes?: number, maxRatio?: number }} [limits]
 * @returns {Promise<ArrayBuffer>}
 */
export async function gunzip(buffer, { maxBytes = Infinity, maxRatio = Infinity } = {}) {
	if (typeof DecompressionStream === 'undefined')
		throw new Error('this runtime has no DecompressionStream to inflate gzip');
	const limit = Math.min(maxBytes, Math.max(buffer.byteLength * maxRatio, 1 << 20));
	const reader = new Blob([/** @type {BlobPart} */ (buffer)])
		.stream()
		.pipeThrough(new DecompressionStream('gzip'))
		.getReader();
	const chunks = [];
	let total = 0;
	try {
		for (;;) {
			const { done, value } = await reader.read();
			if (done) break;
			total += value.byteLength;
			if (total > limit) {
				reader.cancel().catch(() => {});
				const why =
					limit === maxBytes
						? `more than ${maxBytes} bytes (maxInflatedBytes)`
						: `more than ${maxRatio} times its ${buffer.byteLength} bytes (maxInflateRatio)`;
				throw new InflateLimitError(`gzip data inflates to ${why}; not read`);
			}
			chunks.push(value);
		}
	} catch (error) {
		if (error instanceof InflateLimitError) throw error;
		throw new Error(`not valid gzip data (${error?.message ?? error})`, { cause: error });
	}
	const out = new Uint8Array(total);
	let offset = 0;
	for (const chunk of chunks) {
		out.set(chunk, offset);
		offset += chunk.byteLength;
	}
	return out.buffer;
}

class InflateLimitError extends Error {}
