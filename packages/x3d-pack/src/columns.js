// Point data as columns of typed arrays (never one object per point): the
// layout the PLY, text and memory readers produce, and each node's files hold
// (between the passes, points travel as rows: ./rows.js). A schema names the
// columns: positions (Float64 × 3, the input's
// own coordinates), colours (Uint16 × 3: the raw values, 8 or 16 bit, mapped
// to sRGB bytes once the whole input has been seen), normals (Float32 × 3)
// and the extra attributes.

export const ARRAY_TYPES = {
	Int8: Int8Array,
	Uint8: Uint8Array,
	Int16: Int16Array,
	Uint16: Uint16Array,
	Int32: Int32Array,
	Uint32: Uint32Array,
	Float32: Float32Array,
	Float64: Float64Array,
};

/**
 * @typedef {{ name: string, type: keyof typeof ARRAY_TYPES, components: number }} AttributeSpec
 * @typedef {{ color: boolean, normal: boolean, attributes: AttributeSpec[] }} Schema
 * @typedef {{ key: string, ArrayType: any, components: number }} ColumnSpec
 * @typedef {{ count: number, arrays: Record<string, any> }} Columns  arrays keyed by column key
 */

/** @param {Schema} schema @returns {ColumnSpec[]} */
export function columnSpecs(schema) {
	const specs = [{ key: 'position', ArrayType: Float64Array, components: 3 }];
	if (schema.color) specs.push({ key: 'color', ArrayType: Uint16Array, components: 3 });
	if (schema.normal) specs.push({ key: 'normal', ArrayType: Float32Array, components: 3 });
	for (const a of schema.attributes)
		specs.push({ key: `a:${a.name}`, ArrayType: ARRAY_TYPES[a.type], components: a.components });
	return specs;
}

/**
 * @param {ColumnSpec[]} specs
 * @param {number} count
 * @returns {Columns}
 */
export function allocateColumns(specs, count) {
	const arrays = {};
	for (const s of specs) arrays[s.key] = new s.ArrayType(count * s.components);
	return { count, arrays };
}

/** Bytes per point of a schema's columns. */
export function pointBytes(specs) {
	return specs.reduce((sum, s) => sum + s.ArrayType.BYTES_PER_ELEMENT * s.components, 0);
}
