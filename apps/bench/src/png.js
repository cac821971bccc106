// A minimal PNG encoder (8-bit RGBA, no filtering) for the bench's sprite
// textures and saved frames, and the decoder of what it writes (bands.js reads
// saved frames back), on Node's zlib: no image dependency needed.
import { deflateSync, inflateSync } from 'node:zlib';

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
 * A PNG that encodePNG wrote (8-bit RGBA, filter type 0 on every row): anything else is refused.
 * @param {Uint8Array} file
 * @returns {{ width: number, height: number, data: Uint8Array }} RGBA, top row first
 */
export function decodePNG(file) {
	const bytes = Buffer.from(file.buffer, file.byteOffset, file.byteLength);
	if (!bytes.subarray(0, 8).equals(SIGNATURE)) throw new Error('decodePNG: not a PNG file');
	let width = 0;
	let height = 0;
	const idat = [];
	for (let at = 8; at < bytes.length;) {
		const length = bytes.readUInt32BE(at);
		const type = bytes.toString('latin1', at + 4, at + 8);
		const data = bytes.subarray(at + 8, at + 8 + length);
		if (type === 'IHDR') {
			width = data.readUInt32BE(0);
			height = data.readUInt32BE(4);
			if (data[8] !== 8 || data[9] !== 6 || data[12] !== 0)
				throw new Error('decodePNG: only 8-bit RGBA without interlacing (what encodePNG writes)');
		} else if (type === 'IDAT') idat.push(data);
		at += 12 + length;
	}
	const raw = inflateSync(Buffer.concat(idat));
	const row = width * 4;
	if (raw.length !== (row + 1) * height) throw new Error('decodePNG: image data of the wrong size');
	const out = new Uint8Array(row * height);
	for (let y = 0; y < height; y++) {
		if (raw[y * (row + 1)] !== 0)
			throw new Error(`decodePNG: row ${y} is filtered (not encodePNG's)`);
		out.set(raw.subarray(y * (row + 1) + 1, (y + 1) * (row + 1)), y * row);
	}
	return { width, height, data: out };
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
