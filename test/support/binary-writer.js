// Writes X3DOM BinaryGeometry test data: known float64 points (and normals,
// colours, texture coordinates, an index) packed into any attribute type and
// layout, following docs/design.md §2 (X3DOM's quantisation), not the loader's code.
// Used by the Node and browser tests; gzip comes from the caller (node:zlib in Node).

/** Type name → [TypedArray, precisionMax]; precisionMax 1 for floats (docs/design.md §2). */
export const TYPES = {
	Int8: [Int8Array, 127],
	Uint8: [Uint8Array, 255],
	Int16: [Int16Array, 32767],
	Uint16: [Uint16Array, 65535],
	Int32: [Int32Array, 2147483647],
	Uint32: [Uint32Array, 4294967295],
	Float32: [Float32Array, 1],
	Float64: [Float64Array, 1],
};

export const isFloat = (type) => type.startsWith('Float');
export const isUnsigned = (type) => type.startsWith('Uint');

/**
 * @param {object} o
 * @param {string} o.name  file name stem
 * @param {Float64Array | number[]} o.points  x y z per vertex
 * @param {string} [o.coordType]
 * @param {'separate' | 'strided' | 'interleaved'} [o.layout]  strided: 4-value coord records
 *   named `…coord.bin+<stride>` (as X3DOM's own test data); interleaved: one file, `#offset+stride` URLs
 * @param {number[] | Float64Array} [o.colors]  0–1 per component (3 or 4 per vertex with rgba)
 * @param {string} [o.colorType]
 * @param {boolean} [o.rgba]
 * @param {number[] | Float64Array} [o.normals]  unit vectors
 * @param {string} [o.normalType]
 * @param {'vector' | 'angles' | 'packed'} [o.normalEncoding]  packed: θ, φ bytes in position.w
 * @param {number[] | Float64Array} [o.texCoords]  2 per vertex
 * @param {string} [o.texCoordType]
 * @param {number[]} [o.index]
 * @param {string} [o.indexType]
 * @param {number[]} [o.vertexCount]
 * @param {string[]} [o.primType]
 * @param {number[]} [o.position]  override the box centre
 * @param {number[]} [o.size]  override the box size
 * @param {(bytes: Uint8Array) => Uint8Array} [o.gzip]  with it, every file is gzipped and compressed='true'
 * @returns {{ files: Record<string, Uint8Array>, attributes: Record<string, string>, element: string,
 *   position: number[], size: number[] }}
 */
export function packBinaryGeometry(o) {
	const {
		name,
		points,
		coordType = 'Int16',
		layout = 'separate',
		colors,
		colorType = 'Uint8',
		rgba = false,
		normals,
		normalType = 'Int8',
		normalEncoding = 'vector',
		texCoords,
		texCoordType = 'Float32',
		index,
		indexType = 'Uint16',
		gzip,
	} = o;
	const count = points.length / 3;
	const packed = normals && normalEncoding === 'packed';
	const spherical = normals && normalEncoding !== 'vector';
	const interleaved = layout === 'interleaved';
	// X3DOM's _numPosComponents: 4 with spherical normals (w holds them, or is unused when
	// a normal buffer has them), with `+stride` a multiple of 8, and for interleaved
	// buffers whose coord offset (0 here) is a multiple of 8.
	const coordBytes = TYPES[coordType][0].BYTES_PER_ELEMENT;
	const coordValues = spherical || layout === 'strided' || interleaved ? 4 : 3;
	const fourComponents =
		spherical || interleaved || (layout === 'strided' && (coordValues * coordBytes) % 8 === 0);
	const { position, size } = quantisationBox(points, coordType, fourComponents, o);
	const center =
		isUnsigned(coordType) && fourComponents ? position.map((p, k) => p - size[k] / 2) : position;

	const coordMax = TYPES[coordType][1];
	const quantize = (p, k) =>
		isFloat(coordType) ? p : Math.round(((p - center[k]) / size[k]) * coordMax) || 0;
	const records = {
		coord: { type: coordType, values: coordValues, data: [] },
	};
	for (let i = 0; i < count; i++) {
		const row = [0, 1, 2].map((k) => quantize(points[i * 3 + k], k));
		if (packed) row.push(packedAngles(normals, i));
		while (row.length < coordValues) row.push(0);
		records.coord.data.push(row);
	}
	if (normals && !packed) {
		const type = interleaved ? coordType : normalType;
		const max = TYPES[type][1];
		const data = [];
		for (let i = 0; i < count; i++) {
			const n = [normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]];
			const values = spherical ? sphericalUnit(n) : n;
			data.push(values.map((v) => (isFloat(type) ? v : Math.round(v * max))));
		}
		records.normal = { type, values: spherical ? 2 : 3, data };
	}
	if (colors) {
		const type = interleaved ? coordType : colorType;
		const max = TYPES[type][1];
		const components = rgba ? 4 : 3;
		const values = layout === 'strided' ? 4 : components;
		const data = [];
		for (let i = 0; i < count; i++) {
			const row = [];
			for (let k = 0; k < components; k++) {
				const c = colors[i * components + k];
				row.push(isFloat(type) ? c : Math.round(c * max));
			}
			while (row.length < values) row.push(0);
			data.push(row);
		}
		records.color = { type, values, data };
	}
	if (texCoords) {
		const type = interleaved ? coordType : texCoordType;
		const max = TYPES[type][1];
		const data = [];
		for (let i = 0; i < count; i++)
			data.push(
				[0, 1].map((k) =>
					isFloat(type) ? texCoords[i * 2 + k] : Math.round(texCoords[i * 2 + k] * max),
				),
			);
		records.texCoord = { type, values: 2, data };
	}

	const files = {};
	const attributes = {
		vertexCount: (o.vertexCount ?? [index ? index.length : count]).join(' '),
		primType: (o.primType ?? ['POINTS']).map((p) => `"${p}"`).join(' '),
		position: position.join(' '),
		size: size.join(' '),
		coordType,
	};
	if (normals) attributes.normalAsSphericalCoordinates = String(Boolean(spherical));
	if (rgba) attributes.rgbaColors = 'true';
	if (interleaved) {
		// One record per vertex: every attribute's values, all of coordType.
		const order = Object.keys(records);
		const perVertex = order.reduce((sum, key) => sum + records[key].values, 0);
		const [ArrayType] = TYPES[coordType];
		const all = new ArrayType(count * perVertex);
		let offset = 0;
		for (const key of order) {
			const { values, data } = records[key];
			for (let i = 0; i < count; i++) all.set(data[i], i * perVertex + offset);
			attributes[key] = `${name}_interleaved.bin#${offset * coordBytes}+${perVertex * coordBytes}`;
			offset += values;
		}
		files[`${name}_interleaved.bin`] = bytesOf(all);
	} else {
		for (const [key, { type, values, data }] of Object.entries(records)) {
			const [ArrayType] = TYPES[type];
			const array = new ArrayType(count * values);
			data.forEach((row, i) => array.set(row, i * values));
			const stride = values * ArrayType.BYTES_PER_ELEMENT;
			const file = layout === 'strided' ? `${name}_${key}.bin+${stride}` : `${name}_${key}.bin`;
			files[file] = bytesOf(array);
			attributes[key] = file;
			if (key !== 'coord') attributes[`${key}Type`] = type;
		}
	}
	if (index) {
		const [ArrayType] = TYPES[indexType];
		files[`${name}_index.bin`] = bytesOf(ArrayType.from(index));
		attributes.index = `${name}_index.bin`;
		attributes.indexType = indexType;
	}
	if (gzip) {
		for (const file of Object.keys(files)) files[file] = gzip(files[file]);
		attributes.compressed = 'true';
	}
	const element = `<BinaryGeometry ${Object.entries(attributes)
		.map(([key, value]) => `${key}='${value}'`)
		.join(' ')}/>`;
	return { files, attributes, element, position, size };
}

/**
 * position and size that X3DOM's bounding volume (position ± size/2) gives the
 * data's box, with every quantized value in the type's range: signed types use
 * ±precisionMax/2, unsigned with 4 components [0, precisionMax] around the
 * minimum corner, unsigned with 3 components start at `position` itself.
 */
function quantisationBox(points, coordType, fourComponents, o) {
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (let i = 0; i < points.length; i += 3)
		for (let k = 0; k < 3; k++) {
			min[k] = Math.min(min[k], points[i + k]);
			max[k] = Math.max(max[k], points[i + k]);
		}
	let position = min.map((m, k) => (m + max[k]) / 2);
	let size = min.map((m, k) => max[k] - m);
	if (isUnsigned(coordType) && !fourComponents) {
		// v = (p − position)/size · max must be ≥ 0: position at the minimum, size twice the extent.
		position = min.slice();
		size = size.map((s) => 2 * s);
	}
	return { position: o.position ?? position, size: o.size ?? size };
}

/** docs/design.md §2 inverted: θ = acos z, φ = atan2(y, x); as fractions u = θ/π, v = (φ/π + 1)/2. */
export function sphericalUnit([x, y, z]) {
	const theta = Math.acos(Math.max(-1, Math.min(1, z)));
	const phi = Math.atan2(y, x);
	return [theta / Math.PI, (phi / Math.PI + 1) / 2];
}

/** θ and φ as bytes in one 16-bit value: w = 256·round(255 u) + round(255 v). */
function packedAngles(normals, i) {
	const [u, v] = sphericalUnit([normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]]);
	return 256 * Math.round(u * 255) + Math.round(v * 255);
}

function bytesOf(array) {
	return new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
}
