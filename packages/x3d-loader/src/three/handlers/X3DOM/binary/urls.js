// BinaryGeometry's buffer URLs, as X3DOM reads them (BinaryGeometry.parentAdded):
//   'file.bin#offset+stride'  one interleaved buffer: byte offset and stride of this attribute;
//   'file.bin+stride'         a byte stride; the name is fetched as written, `+8` included
//                             (X3DOM's own test data is named `…coordNormalBinary.bin+8`).
// Only the `#…` fragment is not part of the file name.

/**
 * @typedef {object} BinaryURL
 * @property {string} written  the URL as the file writes it
 * @property {string} file  what to fetch
 * @property {boolean} interleaved  `#offset+stride`
 * @property {number} offset  byte offset of the attribute (0 unless interleaved)
 * @property {number} stride  byte stride between vertices; 0 when tightly packed
 */

/** @returns {BinaryURL | null} null for an empty field */
export function parseBinaryURL(value) {
	// SFString in X3DOM; some files quote it as if it were an MFString.
	const written = String(value ?? '')
		.trim()
		.replace(/^"(.*)"$/s, '$1')
		.trim();
	if (written === '') return null;
	const hash = written.lastIndexOf('#');
	if (hash >= 0) {
		const file = written.slice(0, hash);
		const fragment = /^(\d+)\+(\d+)$/.exec(written.slice(hash + 1));
		if (fragment) {
			return {
				written,
				file,
				interleaved: true,
				offset: Number(fragment[1]),
				stride: Number(fragment[2]),
			};
		}
		return { written, file, interleaved: false, offset: 0, stride: 0 };
	}
	const stride = /\+(\d+)$/.exec(written);
	return {
		written,
		file: written,
		interleaved: false,
		offset: 0,
		stride: stride ? Number(stride[1]) : 0,
	};
}
