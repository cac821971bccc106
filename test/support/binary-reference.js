// An independent float64 decode of BinaryGeometry files, written from docs/design.md
// §2 (X3DOM's BinaryGeometry.js and ShaderDynamic.js), for the tests to compare
// the loader against. It reads bytes with DataView, little-endian.

const PRECISION_MAX = {
	int8: 127,
	uint8: 255,
	int16: 32767,
	uint16: 65535,
	int32: 2147483647,
	uint32: 4294967295,
	float32: 1,
	float64: 1,
};
const SIZE = {
	int8: 1,
	uint8: 1,
	int16: 2,
	uint16: 2,
	int32: 4,
	uint32: 4,
	float32: 4,
	float64: 8,
};
const GETTER = {
	int8: 'getInt8',
	uint8: 'getUint8',
	int16: 'getInt16',
	uint16: 'getUint16',
	int32: 'getInt32',
	uint32: 'getUint32',
	float32: 'getFloat32',
	float64: 'getFloat64',
};

/** `file#offset+stride`, `file+stride` or `file`. */
function splitURL(url) {
	const interleaved = /^(.*)#(\d+)\+(\d+)$/.exec(url);
	if (interleaved)
		return {
			file: interleaved[1],
			offset: +interleaved[2],
			stride: +interleaved[3],
			interleaved: true,
		};
	const strided = /\+(\d+)$/.exec(url);
	return { file: url, offset: 0, stride: strided ? +strided[1] : 0, interleaved: false };
}

const numbers = (text, fallback) =>
	text === undefined ? fallback : text.trim().split(/\s+/).map(Number);

/**
 * @param {Record<string, string>} attributes  the BinaryGeometry's attributes as written
 * @param {Record<string, Uint8Array>} files  already inflated
 * @param {number} count  vertices to decode
 * @returns {{ positions: Float64Array, normals?: Float64Array, colors?: Float64Array, uvs?: Float64Array,
 *   center: number[], size: number[], precisionMax: number }}
 */
export function referenceDecode(attributes, files, count) {
	const coordURL = splitURL(attributes.coord);
	const spherical = attributes.normalAsSphericalCoordinates === 'true';
	let positionComponents = spherical ? 4 : 3;
	if (
		coordURL.interleaved ? coordURL.offset % 8 === 0 : coordURL.stride && coordURL.stride % 8 === 0
	)
		positionComponents = 4;
	const typeOf = (field) =>
		(coordURL.interleaved && splitURL(attributes[field]).interleaved
			? attributes.coordType
			: (attributes[`${field}Type`] ?? 'Float32')
		).toLowerCase();
	/** Value `k` of vertex `i` of an attribute. */
	const reader = (field, tightComponents) => {
		const url = splitURL(attributes[field]);
		const type = typeOf(field);
		const bytes = files[url.file];
		const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
		const stride = url.stride || tightComponents * SIZE[type];
		return {
			type,
			value: (i, k) => view[GETTER[type]](url.offset + i * stride + k * SIZE[type], true),
		};
	};

	const coord = reader('coord', positionComponents);
	const size = numbers(attributes.size, [1, 1, 1]);
	const position = numbers(attributes.position, [0, 0, 0]);
	let center = position;
	let scale = size;
	let precisionMax = PRECISION_MAX[coord.type];
	if (coord.type.startsWith('float')) {
		center = [0, 0, 0];
		scale = [1, 1, 1];
		precisionMax = 1;
	} else if (coord.type.startsWith('uint') && positionComponents === 4) {
		center = position.map((p, k) => p - size[k] / 2);
	}
	const positions = new Float64Array(count * 3);
	for (let i = 0; i < count; i++)
		for (let k = 0; k < 3; k++)
			positions[i * 3 + k] = center[k] + (scale[k] * coord.value(i, k)) / precisionMax;

	const result = { positions, center, size: scale, precisionMax };
	// Spherical normals are in position.w unless a normal buffer holds them.
	if (spherical && !attributes.normal) {
		result.normals = new Float64Array(count * 3);
		for (let i = 0; i < count; i++) {
			const w = coord.value(i, 3);
			const u = Math.floor(w / 256) / 255;
			const v = (w / 256 - Math.floor(w / 256)) * (256 / 255);
			result.normals.set(fromAngles(u, v), i * 3);
		}
	} else if (attributes.normal) {
		const normal = reader('normal', spherical ? 2 : 3);
		const max = PRECISION_MAX[normal.type];
		result.normals = new Float64Array(count * 3);
		for (let i = 0; i < count; i++) {
			const n = spherical
				? fromAngles(normal.value(i, 0) / max, normal.value(i, 1) / max)
				: [0, 1, 2].map((k) => normal.value(i, k) / max);
			result.normals.set(n, i * 3);
		}
	}
	if (attributes.color) {
		const components = attributes.rgbaColors === 'true' ? 4 : 3;
		const color = reader('color', components);
		const max = PRECISION_MAX[color.type];
		result.colors = new Float64Array(count * components);
		for (let i = 0; i < count; i++)
			for (let k = 0; k < components; k++)
				result.colors[i * components + k] = color.value(i, k) / max;
	}
	if (attributes.texCoord) {
		const texCoord = reader('texCoord', Number(attributes.numTexCoordComponents ?? 2));
		const max = PRECISION_MAX[texCoord.type];
		result.uvs = new Float64Array(count * 2);
		for (let i = 0; i < count; i++)
			for (let k = 0; k < 2; k++) result.uvs[i * 2 + k] = texCoord.value(i, k) / max;
	}
	return result;
}

function fromAngles(u, v) {
	const theta = Math.PI * u;
	const phi = Math.PI * (v * 2 - 1);
	return [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
}
