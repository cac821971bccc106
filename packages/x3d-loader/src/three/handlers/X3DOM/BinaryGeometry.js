// X3DOM's BinaryGeometry: attributes in .bin files, quantized to integers
// (Int16 positions and Uint8 colours for millions of LiDAR points). The raw
// integers go to the GPU as normalized attributes and the dequantisation
// `pos = center + size · v / precisionMax` becomes the object's matrix
// (float64 on the CPU), so a point costs on the GPU exactly its bytes in the
// file and nothing is converted on the CPU. Semantics: docs/design.md §2, X3DOM's
// BinaryGeometry.js, BinaryContainerSetup.js and ShaderDynamic.js.
import { Box3, BufferAttribute, BufferGeometry, Matrix4, Sphere, Vector3 } from 'three';
import BinaryGeometryType from '../../../core/nodes/X3DOM/BinaryGeometry.js';
import {
	AttributeFactory,
	componentBounds,
	floatCopy,
	hasNonZero,
	typedView,
	vertexCountOf,
	withZeroComponent,
} from './binary/decode.js';
import { extraAttributeStreams } from './binary/attributes.js';
import { BinaryDataError } from './binary/errors.js';
import { gunzip, isGzip } from './binary/inflate.js';
import { quantizedSpaceNormals } from './binary/normals.js';
import { drawElements, groupByPrimitive, splitRanges } from './binary/ranges.js';
import { binaryType, formatCount, TYPE_NAMES } from './binary/types.js';
import { parseBinaryURL } from './binary/urls.js';

/** The attribute buffers, with the field that names their type. */
const STREAMS = [
	{ field: 'coord', typeField: 'coordType' },
	{ field: 'normal', typeField: 'normalType' },
	{ field: 'color', typeField: 'colorType' },
	{ field: 'texCoord', typeField: 'texCoordType' },
];
const AXES = ['x', 'y', 'z'];

async function geometry(node, context) {
	try {
		const layout = readLayout(node, context);
		if (!layout) return null;
		const buffers = await fetchBuffers(layout, node, context);
		if (!buffers) return null;
		return buildParts(layout, buffers, node, context);
	} catch (error) {
		if (!(error instanceof BinaryDataError)) throw error;
		context.error(node, `${error.message}; the shape is left out`, { field: error.field });
		return null;
	}
}

/**
 * The node's fields as buffer layouts: which file, type, offset, stride and
 * components each attribute has. Throws BinaryDataError for what cannot be read.
 */
function readLayout(node, context) {
	const f = node.fields;
	const coordURL = parseBinaryURL(f.coord);
	if (!coordURL) {
		context.warn(node, 'no coord URL: nothing to draw', { field: 'coord' });
		return null;
	}
	const spherical = f.normalAsSphericalCoordinates;
	// X3DOM's _numPosComponents: 4 with spherical normals, and 4 when the interleaved
	// offset, or the stride alone, is a multiple of 8. It decides the centre of unsigned types.
	let positionComponents = spherical ? 4 : 3;
	if (
		coordURL.interleaved
			? coordURL.offset % 8 === 0
			: coordURL.stride > 0 && coordURL.stride % 8 === 0
	)
		positionComponents = 4;
	// Spherical normals: (θ, φ) in a normal buffer of two components when the node names
	// one, else packed in position.w. (X3DOM's shader always takes w, since its
	// position then has 4 components; an explicit normal buffer is honoured here.)
	const normalsInW = spherical && !parseBinaryURL(f.normal);
	const components = {
		coord: normalsInW ? 4 : 3,
		normal: spherical ? 2 : 3,
		color: f.rgbaColors ? 4 : 3,
		texCoord: f.numTexCoordComponents,
	};
	if (!(components.texCoord >= 1 && components.texCoord <= 4) && f.texCoord)
		throw new BinaryDataError(
			`numTexCoordComponents ${components.texCoord} is not 1 to 4`,
			'numTexCoordComponents',
		);
	const streams = {};
	for (const { field, typeField } of STREAMS) {
		const url = field === 'coord' ? coordURL : parseBinaryURL(f[field]);
		if (!url) continue;
		// X3DOM: the attributes of one interleaved buffer all have the coord's type.
		const usesCoordType = coordURL.interleaved && url.interleaved;
		const typeName = usesCoordType ? f.coordType : f[typeField];
		const type = binaryType(typeName);
		if (!type)
			throw new BinaryDataError(
				`unknown ${usesCoordType ? 'coordType' : typeField} '${typeName}' (expected one of ${TYPE_NAMES.join(', ')})`,
				usesCoordType ? 'coordType' : typeField,
			);
		if (
			usesCoordType &&
			field !== 'coord' &&
			node.has(typeField) &&
			binaryType(f[typeField]) !== type
		)
			context.warn(
				node,
				`${typeField} '${f[typeField]}' is not used: the attributes of the interleaved coord '${coordURL.written}' are all ${type.name} (coordType)`,
				{ field: typeField },
			);
		const used = components[field];
		const tight = field === 'coord' ? positionComponents : used;
		const what = `${field} '${url.written}'`;
		const stride = url.stride ? url.stride / type.bytes : tight;
		const offset = url.offset / type.bytes;
		if (!Number.isInteger(stride) || !Number.isInteger(offset))
			throw new BinaryDataError(
				`${what}: offset ${url.offset} and stride ${url.stride} bytes must be whole numbers of ${type.name} values (${type.bytes} bytes each)`,
				field,
			);
		if (stride < used)
			throw new BinaryDataError(
				`${what}: a stride of ${url.stride} bytes is shorter than ${used} ${type.name} components`,
				field,
			);
		streams[field] = { field, url, type, used, layout: { offset, stride }, what };
	}
	for (const stream of extraAttributeStreams(node, context)) streams[stream.field] = stream;
	let index = null;
	const indexURL = parseBinaryURL(f.index);
	if (indexURL) {
		const type = binaryType(f.indexType);
		if (!type || type.float)
			throw new BinaryDataError(
				`indexType '${f.indexType}' is not an integer type (Uint8, Uint16 or Uint32)`,
				'indexType',
			);
		index = { field: 'index', url: indexURL, type, what: `index '${indexURL.written}'` };
	}
	for (const field of ['tangent', 'binormal'])
		if (f[field])
			context.warn(node, `${field} buffers are not used (X3DOM does not use them either)`, {
				field,
			});
	return { streams, index, positionComponents, normalsInW, spherical };
}

/**
 * Fetches every distinct file once, in parallel, through the LoadingManager
 * (an interleaved file serves all its attributes); inflates them if `compressed`.
 * @returns {Promise<Map<string, ArrayBuffer> | null>} null when coord or index did not load
 */
async function fetchBuffers(layout, node, context) {
	const wanted = [layout.index, ...Object.values(layout.streams)].filter(Boolean);
	const files = new Map();
	for (const stream of wanted) if (!files.has(stream.url.file)) files.set(stream.url.file, stream);
	const loaded = await Promise.all(
		[...files].map(async ([file, stream]) => {
			const result = await context.loadFile([file], node, {
				responseType: 'arraybuffer',
				field: stream.field,
			});
			if (!result) return [file, null];
			let data = result.data;
			// A server may have sent it with Content-Encoding: gzip, already inflated.
			if (node.fields.compressed && isGzip(data)) {
				try {
					data = await gunzip(data, context.inflateLimits());
				} catch (error) {
					throw new BinaryDataError(
						`${stream.field} '${file}' does not inflate as gzip (compressed is true): ${error?.message ?? error}`,
						stream.field,
					);
				}
			}
			return [file, data];
		}),
	);
	const buffers = new Map(/** @type {Array<[string, ArrayBuffer | null]>} */ (loaded));
	// A missing file has been warned about by loadFile; without positions or index nothing can be drawn.
	if (!buffers.get(layout.streams.coord.url.file)) return null;
	if (layout.index && !buffers.get(layout.index.url.file)) return null;
	for (const stream of Object.values(layout.streams))
		if (!buffers.get(stream.url.file)) delete layout.streams[stream.field];
	return buffers;
}

/** @typedef {import('../../../../types/index.js').GeometryPart} GeometryPart */

function buildParts(layout, buffers, node, context) {
	const f = node.fields;
	const warn = (message, field) => context.warn(node, message, { field });
	const { streams, index } = layout;
	viewStreams(layout, buffers);
	const coord = streams.coord;
	const { ranges, total } = splitRanges(
		f.vertexCount,
		f.primType,
		index ? index.array.length : coord.count,
		{ indexed: Boolean(index), what: index ? index.what : coord.what, warn },
	);
	if (total === 0) return null;
	const needed = reachedVertices(layout, total);

	const quantisation = dequantisation(coord, layout, node);
	for (const k of quantisation.flatAxes) {
		if (!hasNonZero(coord.array, coord.layout, coord.count, k)) continue;
		// In a copy: the fetched buffer may be THREE.Cache's or another node's.
		const flattened = withZeroComponent(coord.array, coord.layout, coord.count, k);
		for (const stream of Object.values(streams))
			if (stream.array === coord.array && stream !== coord) stream.array = flattened;
		coord.array = flattened;
	}
	const factory = new AttributeFactory();
	const position = positionAttribute(coord, quantisation, node, context.options, factory, needed);
	const attributes = { position: position.attribute };
	if (streams.color) attributes.color = valueAttribute(streams.color, factory, streams.color.used);
	for (const stream of Object.values(streams))
		if (stream.attribute) attributes[stream.attribute] = extraAttribute(stream, factory);
	let vertexIds = null;
	if (streams.texCoord) {
		if (f.idsPerVertex) vertexIds = idsOf(streams.texCoord, streams.texCoord.count);
		else
			attributes.uv = valueAttribute(streams.texCoord, factory, Math.min(2, streams.texCoord.used));
	}

	const groups = groupByPrimitive(ranges);
	const has = (primitive) => groups.some((group) => group.primitive === primitive);
	// X3DOM never lights POINTS: their normals are read only when pointLighting asks for
	// them (a cost the scene has not asked for otherwise). How points are lit is decided
	// where their material is chosen (materials.js); this reports the facts.
	const litPoints = f.lit && context.options.pointLighting === 'normals' && has('points');
	// Normals only where something is lit by them (lines are unlit).
	const fileNormals =
		(f.lit && has('triangles')) || litPoints
			? normalAttribute(layout, position.scale, coord.count, factory)
			: null;

	let sourceIndex = null;
	const parts = groups.map(
		/** @returns {GeometryPart} */ ({ primitive, ranges: members }) => {
			const geometry = new BufferGeometry();
			for (const [name, attribute] of Object.entries(attributes))
				geometry.setAttribute(name, attribute);
			const litTriangles = primitive === 'triangles' && f.lit;
			const draw = drawElements(members, {
				index: index ? index.array : null,
				ccw: f.ccw,
				vertexCount: coord.count,
				warn,
				// Normals computed over the ranges need them as an index list.
				forceIndex: litTriangles && (!fileNormals || !f.normalPerVertex),
			});
			if (draw.generated) geometry.setIndex(new BufferAttribute(draw.index, 1));
			else {
				if (draw.index) geometry.setIndex((sourceIndex ??= new BufferAttribute(draw.index, 1)));
				geometry.setDrawRange(draw.start, draw.count);
			}
			let drawn = geometry;
			if (litTriangles && !f.normalPerVertex) {
				// X3DOM: per-face normals, on a triangle soup (the file's normals are not used).
				drawn = geometry.toNonIndexed();
				drawn.computeVertexNormals();
			} else if (litTriangles || (primitive === 'points' && litPoints)) {
				if (fileNormals) drawn.setAttribute('normal', fileNormals);
				else if (litTriangles) drawn.computeVertexNormals();
			}
			drawn.boundingBox = position.box.clone();
			drawn.boundingSphere = position.sphere.clone();
			if (vertexIds) drawn.userData.vertexIds = vertexIds;
			return {
				geometry: drawn,
				primitive,
				vertexColors: Boolean(attributes.color),
				vertexAlpha: attributes.color?.itemSize === 4,
				colorSpace: 'srgb', // the file's values, uploaded as they are
				normals: Boolean(drawn.attributes.normal),
				solid: f.solid,
				lit: f.lit && primitive !== 'lines' ? undefined : false, // lines are unlit
				matrix: position.matrix.clone(),
			};
		},
	);
	if (!context.options.keepBinaryData) releaseAfterUpload(parts);
	return parts;
}

/** Typed views of the fetched buffers, one per (file, type): the attributes of an interleaved file share theirs. */
function viewStreams({ streams, index }, buffers) {
	const views = new Map();
	for (const stream of [...Object.values(streams), index].filter(Boolean)) {
		if (stream.block) {
			// A view of the block alone (its values checked, not its neighbours').
			const values = stream.block;
			stream.array = typedView(
				buffers.get(stream.url.file),
				stream.type,
				stream.what,
				stream.field,
				{
					offset: stream.layout.offset,
					length: values,
				},
			);
			stream.layout = { offset: 0, stride: stream.used };
			stream.count = values / stream.used;
			continue;
		}
		const key = `${stream.url.file}\n${stream.type.name}`;
		if (!views.has(key)) {
			const type = stream === index ? unsignedIndexType(stream.type) : stream.type;
			views.set(key, typedView(buffers.get(stream.url.file), type, stream.what, stream.field));
		}
		stream.array = views.get(key);
		if (stream === index) continue;
		stream.count = vertexCountOf(stream.array.length, { ...stream.layout, used: stream.used });
		if (!stream.url.stride && stream.array.length % stream.layout.stride !== 0)
			throw new BinaryDataError(
				`${stream.what} has ${formatCount(stream.array.length)} ${stream.type.name} values, not a whole number of ${stream.layout.stride}-component vertices`,
				stream.field,
			);
	}
}

/** Vertices the draw reaches (through the index, if any), which every attribute must hold. */
function reachedVertices({ streams, index }, total) {
	let needed = total;
	if (index) {
		let max = 0;
		const indices = index.array;
		for (let i = 0; i < total; i++) if (indices[i] > max) max = indices[i];
		needed = max + 1;
	}
	for (const stream of Object.values(streams)) {
		if (stream.count >= needed) continue;
		const says = index
			? `${index.what} points at vertex ${formatCount(needed - 1)}`
			: `vertexCount says ${formatCount(total)}`;
		throw new BinaryDataError(
			`${stream.what} holds ${formatCount(stream.count)} vertices, ${says}`,
			stream.field,
		);
	}
	return needed;
}

/** Index views read unsigned: Int16 bytes as Uint16 (negative values then fail the range check). */
function unsignedIndexType(type) {
	return binaryType(type.name.replace(/^Int/, 'Uint'));
}

/**
 * The dequantisation `pos = center + size · v / precisionMax` as a scale and a
 * translation (for normalized attributes, which are v / precisionMax already).
 * Floats are drawn as they are (X3DOM: centre 0, size 1).
 */
function dequantisation(coord, layout, node) {
	const center = [0, 0, 0];
	const scale = [1, 1, 1];
	if (coord.type.float) return { center, scale, flatAxes: [] };
	const { position, size } = node.fields;
	const bad = AXES.findIndex((_, k) => !(size[k] >= 0 && Number.isFinite(size[k])));
	if (bad >= 0)
		throw new BinaryDataError(
			`size ${size.join(' ')} has a ${size[bad] < 0 ? 'negative' : 'non-finite'} ${AXES[bad]} axis`,
			'size',
		);
	if (!position.every(Number.isFinite))
		throw new BinaryDataError(`position ${position.join(' ')} is not finite`, 'position');
	// X3DOM: unsigned types with 4 position components are relative to the box's minimum corner.
	const minCorner = !coord.type.signed && layout.positionComponents === 4;
	const largest = Math.max(...size);
	const flatAxes = [];
	for (let k = 0; k < 3; k++) {
		center[k] = minCorner ? position[k] - size[k] / 2 : position[k];
		// A flat axis (size 0) draws every point at the centre. The matrix keeps a
		// non-zero scale there, so that it stays invertible (normals, raycasting),
		// and the values on that axis are made 0.
		scale[k] = size[k] > 0 ? size[k] : largest > 0 ? largest : 1;
		if (size[k] === 0) flatAxes.push(k);
	}
	return { center, scale, flatAxes };
}

/**
 * The position attribute, its object matrix (float64) and its bounds in the
 * attribute's own (quantized) space, so that with the matrix three.js culls
 * against the decoded positions.
 */
function positionAttribute(coord, { center, scale }, node, options, factory, needed) {
	const { type, array, layout } = coord;
	const { position, size } = node.fields;
	const grid = { min: type.signed ? -1 : 0, max: 1 };
	const box = new Box3();
	if (!type.float && (options.binaryBounds ?? 'declared') === 'declared') {
		// X3DOM's own bounding volume, position ± size/2 (X3DBinaryContainerGeometryNode.getVolume),
		// grown by one quantisation step (a writer's rounding puts points up to half
		// a step outside it) and kept within what the type can represent. No pass
		// over the data: 10⁷ points load in a few milliseconds.
		const step = 1 / type.precisionMax;
		for (let k = 0; k < 3; k++) {
			const lo = size[k] > 0 ? (position[k] - size[k] / 2 - center[k]) / scale[k] - step : 0;
			const hi = size[k] > 0 ? (position[k] + size[k] / 2 - center[k]) / scale[k] + step : 0;
			box.min.setComponent(k, Math.max(grid.min, lo));
			box.max.setComponent(k, Math.min(grid.max, hi));
		}
	} else {
		// From the data: what the GPU sees of every vertex the draw reaches.
		const { min, max } = componentBounds(array, layout, Math.min(coord.count, needed));
		if (min.some((v, k) => !(v <= max[k]))) box.makeEmpty();
		else {
			if (type.name === 'Float64') for (let k = 0; k < 3; k++) center[k] = (min[k] + max[k]) / 2;
			const seen = (v, k) =>
				type.float ? v - center[k] : Math.max(grid.min, v / type.precisionMax);
			box.min.fromArray(min.map(seen));
			box.max.fromArray(max.map(seen));
		}
	}
	let attribute;
	if (type.uploadable) {
		// Where the record has a fourth value (`+8` files, w), read it too: 16- and 8-bit
		// formats of 3 components are missing in D3D11 and many Vulkan drivers, and
		// ANGLE converts those at the first draw (400 ms per million points on
		// SwiftShader), while 4 components upload as they are. The shader ignores w.
		const itemSize = !type.float && layout.offset + 4 <= layout.stride ? 4 : 3;
		attribute = factory.attribute(array, layout, itemSize, !type.float);
	} else if (type.float)
		// Float64: relative to the data's centre, which goes into the matrix (docs/design.md §6).
		attribute = new BufferAttribute(floatCopy(array, layout, coord.count, 3, 1, center), 3);
	else
		attribute = new BufferAttribute(
			floatCopy(array, layout, coord.count, 3, 1 / type.precisionMax),
			3,
		);
	const sphere = new Sphere();
	if (box.isEmpty()) sphere.makeEmpty();
	else sphere.set(box.getCenter(new Vector3()), box.getSize(new Vector3()).length() / 2);
	const matrix = new Matrix4()
		.makeScale(scale[0], scale[1], scale[2])
		.setPosition(center[0], center[1], center[2]);
	return { attribute, matrix, scale, box, sphere };
}

/** Colours and texture coordinates: values / precisionMax, which normalized attributes are. */
function valueAttribute(stream, factory, itemSize) {
	const { type, array, layout, count } = stream;
	if (type.uploadable) return factory.attribute(array, layout, itemSize, !type.float);
	return new BufferAttribute(
		floatCopy(array, layout, count, itemSize, 1 / type.precisionMax),
		itemSize,
	);
}

/** An x3d-pack attribute: the values as they are; Float32 where the GPU cannot read the type (see types.js). */
function extraAttribute(stream, factory) {
	const { type, array, layout, count, used } = stream;
	if (type.uploadable) return factory.attribute(array, layout, used, false);
	return new BufferAttribute(floatCopy(array, layout, count, used), used);
}

/** idsPerVertex: X3DOM's vertex ids `t[2i+1]·65536 + t[2i]`, kept on the CPU (three.js draws no ids). */
function idsOf(stream, count) {
	const { array, layout } = stream;
	const ids = new Float64Array(count);
	for (let i = 0, j = layout.offset; i < count; i++, j += layout.stride)
		ids[i] = array[j + 1] * 65536 + array[j];
	return ids;
}

/**
 * The file's normals for lighting, in the quantized space (see binary/normals.js):
 * as they are when the scale is uniform, rewritten once otherwise. Null without any.
 */
function normalAttribute(layout, scale, vertexCount, factory) {
	const { coord, normal } = layout.streams;
	if (layout.normalsInW)
		return quantizedSpaceNormals({ kind: 'packed', ...pick(coord) }, scale, vertexCount);
	if (!normal) return null;
	const uniform = scale[0] === scale[1] && scale[1] === scale[2];
	if (!layout.spherical && uniform && normal.type.uploadable)
		return factory.attribute(normal.array, normal.layout, 3, !normal.type.float);
	return quantizedSpaceNormals(
		{ kind: layout.spherical ? 'angles' : 'vector', ...pick(normal) },
		scale,
		Math.min(normal.count, vertexCount),
	);
}

const pick = ({ array, layout, type }) => ({ array, layout, type });

/** After the upload three.js needs no CPU copy; loader option keepBinaryData keeps them (for raycasting). */
function releaseAfterUpload(parts) {
	const owners = new Set();
	for (const { geometry } of parts) {
		for (const attribute of Object.values(geometry.attributes))
			owners.add(attribute.isInterleavedBufferAttribute ? attribute.data : attribute);
		if (geometry.index) owners.add(geometry.index);
	}
	for (const owner of owners) owner.onUpload(releaseArray);
}

/** @this {{ array: import("three").TypedArray | null, releasedByteLength?: number }} */
function releaseArray() {
	// computeStats still counts the GPU bytes of a released buffer.
	this.releasedByteLength = this.array.byteLength;
	this.array = null;
}

export default { type: BinaryGeometryType, geometry };
