// The names BinaryGeometry's *Type fields and primType take, matched
// case-insensitively (the thesis writes `UInt8`, X3DOM itself `Uint8`).

/**
 * precisionMax is X3DOM's divisor (getPrecisionMax): the decoded value is v / precisionMax.
 * It is also what WebGL divides a normalized attribute by, so integers of up to
 * 16 bits go to the GPU as they are (WebGL clamps signed ones at -1, X3DOM does
 * not: -32768 gives -1 here and -1.00003 in X3DOM).
 * @typedef {{ name: string, ArrayType: new (...args: any[]) => import('three').TypedArray,
 *   bytes: number, precisionMax: number, signed: boolean, float: boolean, uploadable: boolean,
 *   min: number }} BinaryType
 */

/** @type {BinaryType[]} */
const TYPES = [
	integer('Int8', Int8Array, true),
	integer('Uint8', Uint8Array, false),
	integer('Int16', Int16Array, true),
	integer('Uint16', Uint16Array, false),
	// three.js binds Int32/Uint32 attributes with vertexAttribIPointer (as integers),
	// which float shader inputs cannot read: these become Float32, same size.
	{ ...integer('Int32', Int32Array, true), uploadable: false },
	{ ...integer('Uint32', Uint32Array, false), uploadable: false },
	floating('Float32', Float32Array, true),
	floating('Float64', Float64Array, false),
];

function integer(name, ArrayType, signed) {
	const bits = ArrayType.BYTES_PER_ELEMENT * 8;
	return {
		name,
		ArrayType,
		bytes: ArrayType.BYTES_PER_ELEMENT,
		precisionMax: signed ? 2 ** (bits - 1) - 1 : 2 ** bits - 1,
		signed,
		float: false,
		uploadable: true,
		min: signed ? -(2 ** (bits - 1)) : 0,
	};
}

function floating(name, ArrayType, uploadable) {
	const bytes = ArrayType.BYTES_PER_ELEMENT;
	return {
		name,
		ArrayType,
		bytes,
		precisionMax: 1,
		signed: true,
		float: true,
		uploadable,
		min: -Infinity,
	};
}

const BY_NAME = new Map(TYPES.map((type) => [type.name.toLowerCase(), type]));

export const TYPE_NAMES = TYPES.map((type) => type.name);

/** @returns {BinaryType | undefined} */
export function binaryType(name) {
	return BY_NAME.get(String(name).trim().toLowerCase());
}

/** X3DOM's primType names (x3dom.Utils.primTypeDic, case-insensitive), and what three.js draws them as. */
const PRIMITIVES = {
	POINTS: 'points',
	LINES: 'lines',
	LINESTRIP: 'lines',
	LINELOOP: 'lines',
	TRIANGLES: 'triangles',
	TRIANGLESTRIP: 'triangles',
	TRIANGLEFAN: 'triangles',
};

export const PRIM_TYPE_NAMES = Object.keys(PRIMITIVES);

/** @returns {{ mode: string, primitive: 'points' | 'lines' | 'triangles' } | undefined} */
export function primType(name) {
	const mode = String(name).trim().toUpperCase();
	const primitive = PRIMITIVES[mode];
	return primitive ? { mode, primitive } : undefined;
}

/** 1234567 → '1,234,567', for messages. */
export function formatCount(value) {
	return Number.isFinite(value) ? value.toLocaleString('en-US') : String(value);
}
