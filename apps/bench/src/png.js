// A minimal PNG encoder (8-bit RGBA, no filtering) for the bench's sprite
// textures and saved frames, on Node's zlib: no image dependency needed.
import { deflateSync } from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

const CRC_TABLE = (() => {
	const table = new Uint32Array(256);
	for (let n = 0; n < 256; n++) {
		let c = n;
		for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
		table[n] = c >>> 0;
	}
	return table;
})();

/** CRC-32 as PNG (and zlib, gzip) define it. */
export function crc32(bytes) {
	let c = 0xffffffff;
	for (const byte of bytes) c = CRC_TABLE[(c ^ byte) & 0xff] ^ (c >>> 8);
	return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
	const head = Buffer.alloc(8);
	head.writeUInt32BE(data.length, 0);
	head.write(type, 4, 'latin1');
	const tail = Buffer.alloc(4);
	tail.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
	return Buffer.concat([head, data, tail]);
}

/**
 * @param {number} width
 * @param {number} height
 * @param {Uint8Array} rgba  top row first
 * @returns {Buffer} the PNG file
 */
export function encodePNG(width, height, rgba) {
	if (rgba.length !== width * height * 4) {
		throw new Error(`encodePNG: ${rgba.length} bytes for ${width}×${height} RGBA`);
	}
	const header = Buffer.alloc(13);
	header.writeUInt32BE(width, 0);
	header.writeUInt32BE(height, 4);
	header[8] = 8; // bit depth
	header[9] = 6; // RGBA
	const row = width * 4;
	const raw = Buffer.alloc((row + 1) * height); // each row starts with filter type 0
	for (let y = 0; y < height; y++) {
		raw.set(rgba.subarray(y * row, (y + 1) * row), y * (row + 1) + 1);
	}
	return Buffer.concat([
		SIGNATURE,
		chunk('IHDR', header),
		chunk('IDAT', deflateSync(raw)),
		chunk('IEND', Buffer.alloc(0)),
	]);
}

/**
 * The thesis's sprite: a grey disc filling a size×size texture, transparent
 * outside, with a one-pixel anti-aliased rim (alpha = covered fraction).
 * @returns {Uint8Array} RGBA, top row first
 */
export function greyCircle(size, grey = 200) {
	const rgba = new Uint8Array(size * size * 4);
	const radius = size / 2;
	for (let y = 0; y < size; y++) {
		for (let x = 0; x < size; x++) {
			const distance = Math.hypot(x + 0.5 - radius, y + 0.5 - radius);
			const coverage = Math.min(1, Math.max(0, radius - distance + 0.5));
			const i = (y * size + x) * 4;
			rgba[i] = rgba[i + 1] = rgba[i + 2] = grey;
			rgba[i + 3] = Math.round(coverage * 255);
		}
	}
	return rgba;
}
