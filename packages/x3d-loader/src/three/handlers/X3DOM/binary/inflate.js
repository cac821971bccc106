// `compressed='true'`: each buffer is a gzip stream (older X3DOM gunzipped them
// itself; 1.8.2+ dropped it). Inflated with the platform's DecompressionStream
// (browsers, Node 18+), so no inflater ships with the loader.

const GZIP_MAGIC = [0x1f, 0x8b];

/** True when the bytes start a gzip stream. */
export function isGzip(buffer) {
	const bytes = new Uint8Array(buffer, 0, Math.min(2, buffer.byteLength));
	return bytes[0] === GZIP_MAGIC[0] && bytes[1] === GZIP_MAGIC[1];
}

/**
 * @param {ArrayBuffer} buffer
 * @returns {Promise<ArrayBuffer>}
 */
export async function gunzip(buffer) {
	if (typeof DecompressionStream === 'undefined')
		throw new Error('this runtime has no DecompressionStream to inflate gzip');
	const stream = new Blob([buffer]).stream().pipeThrough(new DecompressionStream('gzip'));
	return new Response(stream).arrayBuffer();
}
