// X3D field types and their parsers for the XML encoding (19776-1, 5.3).
// SF numeric fields become numbers or short arrays; MF numeric fields become
// flat typed arrays (float32 for *f, float64 for *d and MFTime, int32 for MFInt32).
import { parseCSSColor } from './css-colors.js';
import { scanNumbers } from './numbers.js';

/** Components per value, for the vector-like types. */
const WIDTH = {
	SFVec2f: 2,
	SFVec3f: 3,
	SFVec4f: 4,
	SFVec2d: 2,
	SFVec3d: 3,
	SFVec4d: 4,
	SFColor: 3,
	SFColorRGBA: 4,
	SFRotation: 4,
	SFMatrix3f: 9,
	SFMatrix4f: 16,
	SFMatrix3d: 9,
	SFMatrix4d: 16,
	MFFloat: 1,
	MFDouble: 1,
	MFTime: 1,
	MFInt32: 1,
	MFVec2f: 2,
	MFVec3f: 3,
	MFVec4f: 4,
	MFVec2d: 2,
	MFVec3d: 3,
	MFVec4d: 4,
	MFColor: 3,
	MFColorRGBA: 4,
	MFRotation: 4,
	MFMatrix3f: 9,
	MFMatrix4f: 16,
};

const MF_ARRAY = {
	MFFloat: Float32Array,
	MFVec2f: Float32Array,
	MFVec3f: Float32Array,
	MFVec4f: Float32Array,
	MFColor: Float32Array,
	MFColorRGBA: Float32Array,
	MFRotation: Float32Array,
	MFMatrix3f: Float32Array,
	MFMatrix4f: Float32Array,
	MFDouble: Float64Array,
	MFTime: Float64Array,
	MFVec2d: Float64Array,
	MFVec3d: Float64Array,
	MFVec4d: Float64Array,
	MFInt32: Int32Array,
};

export const FIELD_TYPES = new Set([
	'SFBool',
	'SFInt32',
	'SFFloat',
	'SFDouble',
	'SFTime',
	'SFString',
	'SFImage',
	'SFNode',
	'MFBool',
	'MFString',
	'MFNode',
	'MFImage',
	...Object.keys(WIDTH),
]);

/** True for SFNode and MFNode: fields that hold child nodes, not attribute text. */
export const isNodeType = (type) => type === 'SFNode' || type === 'MFNode';

/** Values per element of a vector-like type (3 for SFVec3f and MFVec3f), else 1. */
export const componentsOf = (type) => WIDTH[type] ?? 1;

/**
 * Parses the text `text[start, end)` (a raw, entity-decoded attribute value) as a value of `type`.
 * Problems go to `report(message)`; the value returned is then the best repair
 * (numbers that do not parse become NaN, a short SF vector is padded from the default).
 *
 * @param {string} type  an X3D field type name
 * @param {string} text
 * @param {(message: string, invalid?: string) => void} report  `invalid`: the problem, when the value is rejected whole
 * @param {unknown} [fallback]  the field's default, used to repair short SF vectors
 * @param {number} [start]
 * @param {number} [end]
 */
export function parseFieldValue(type, text, report, fallback, start = 0, end = text.length) {
	// A number that does not parse, or is not finite in the field's precision,
	// makes the whole value invalid (X3D: an error): the default is used, so that
	// nothing downstream ever sees NaN or Infinity.
	let invalid = '';
	const more = (count) => (count > 1 ? ` (and ${count - 1} more)` : '');
	const badToken = (token, _offset, count) => {
		invalid ||= `'${clip(token)}' is not a number${more(count)}`;
	};
	const nonFinite = (token, _offset, count) => {
		invalid ||= `'${clip(token)}' is not a finite ${precisionOf(type)} number${more(count)}`;
	};
	// Colour components lie in [0,1] (19775-1, 5.3.3): 3e38 would overflow the sRGB decoding.
	const checkColor = (values) => {
		for (let i = 0; i < values.length; i++)
			if (!(values[i] >= 0 && values[i] <= 1)) {
				invalid = `colour component ${values[i]} is outside [0,1]`;
				return;
			}
	};
	const useDefault = () => {
		const value = fallback ?? (MF_ARRAY[type] ? new MF_ARRAY[type](0) : fallback);
		// The problem alone as well, for callers that choose their own fallback (parse.js's aliases).
		report(`${invalid}; the default ${describeDefault(value)} is used`, invalid);
		return value;
	};
	switch (type) {
		case 'SFString':
			return text.slice(start, end);
		case 'SFBool':
			return parseBool(text.slice(start, end).trim(), report, fallback);
		case 'MFBool':
			return splitWords(text.slice(start, end)).map((word) => parseBool(word, report, false));
		case 'MFString':
			return parseMFString(text.slice(start, end), report);
		case 'SFInt32':
		case 'SFFloat':
		case 'SFDouble':
		case 'SFTime': {
			const values = scanNumbers(text, start, end, Float64Array, badToken, nonFinite);
			if (!invalid && values.length > 0 && !fitsPrecision(type, values[0]))
				nonFinite(String(values[0]), 0, 1);
			if (invalid) return useDefault();
			if (values.length !== 1) {
				if (values.length === 0) {
					report(`expected one number, found none`);
					return fallback;
				}
				report(`expected one number, found ${values.length}; using the first`);
			}
			return type === 'SFInt32' ? Math.trunc(values[0]) : values[0];
		}
		case 'SFImage':
			return parseImage(text, start, end, report, fallback);
		case 'SFNode':
		case 'MFNode':
			report(`a node field cannot be set from an attribute`);
			return fallback;
		case 'MFImage':
			report(`MFImage is not supported`);
			return fallback;
	}
	const width = WIDTH[type];
	if (width === undefined) {
		report(`unknown field type ${type}`);
		return text.slice(start, end);
	}
	const ArrayType = MF_ARRAY[type];
	if ((type === 'MFColor' || type === 'MFColorRGBA') && end - start < 256) {
		const css = cssColor(text.slice(start, end), width);
		if (css) return Float32Array.from(css);
	}
	if (ArrayType) {
		const values = scanNumbers(text, start, end, ArrayType, badToken, nonFinite);
		if (!invalid && COLOR.test(type)) checkColor(values);
		if (invalid) return useDefault();
		if (values.length % width !== 0) {
			const whole = values.length - (values.length % width);
			report(
				`${values.length} numbers is not a whole number of ${type} values (${width} each); the last ${values.length - whole} dropped`,
			);
			return values.subarray(0, whole);
		}
		return values;
	}
	// SF vectors, colours, rotations, matrices: a plain array of `width` numbers.
	if (type === 'SFColor' || type === 'SFColorRGBA') {
		const css = cssColor(text.slice(start, end), width);
		if (css) return css;
	}
	const values = scanNumbers(text, start, end, Float64Array, badToken, nonFinite);
	if (!invalid) {
		const wide = values.find((value) => !fitsPrecision(type, value));
		if (wide !== undefined) nonFinite(String(wide), 0, 1);
	}
	if (!invalid && COLOR.test(type)) checkColor(values);
	if (invalid) return useDefault();
	if (values.length !== width) {
		report(`expected ${width} numbers for ${type}, found ${values.length}`);
		const repaired = Array.from(values.subarray(0, width));
		for (let i = repaired.length; i < width; i++)
			repaired.push(Array.isArray(fallback) ? fallback[i] : 0);
		return repaired;
	}
	return Array.from(values);
}

const COLOR = /^(SF|MF)Color(RGBA)?$/;

/** Single-precision types (*f, SFFloat, colours, rotations) hold at most ±3.4·10³⁸; SFInt32 an int32. */
const SINGLE = /^(SF|MF)(Float|Vec[234]f|Color|ColorRGBA|Rotation|Matrix[34]f)$/;

function precisionOf(type) {
	if (SINGLE.test(type)) return 'single-precision';
	if (type.endsWith('Int32')) return 'int32';
	return 'double-precision';
}

function fitsPrecision(type, value) {
	if (type === 'SFInt32') return value >= -2147483648 && value < 2147483648;
	if (SINGLE.test(type)) return Number.isFinite(Math.fround(value));
	return Number.isFinite(value);
}

/** A field's default as a message shows it: `0 0 1 0`, `empty`. */
function describeDefault(value) {
	if (value === undefined || value === null) return '(none)';
	if (typeof value === 'object' && 'length' in value) {
		if (value.length === 0) return '(empty)';
		return value.length <= 16 ? Array.from(value).join(' ') : `(${value.length} values)`;
	}
	if (typeof value === 'object') return '(empty)';
	return String(value);
}

const clip = (token) => (token.length > 40 ? `${token.slice(0, 40)}…` : token);

/**
 * A declared range, written as X3D's field tables write it: `[0,1]`, `(0,∞)`, `[-1,1]`, `(0,π)`.
 * @returns {{ min: number, max: number, minOpen: boolean, maxOpen: boolean, text: string } | null}
 */
export function parseRange(text) {
	if (!text) return null;
	const match = /^([[(])\s*([^,]*?)\s*,\s*([^\])]*?)\s*([\])])$/.exec(text);
	if (!match) throw new Error(`field range ${text} is not of the form [a,b] or (a,b)`);
	const bound = (word) =>
		({ '∞': Infinity, '-∞': -Infinity, π: Math.PI, 'π/2': Math.PI / 2 })[word] ?? Number(word);
	const range = {
		min: bound(match[2]),
		max: bound(match[3]),
		minOpen: match[1] === '(',
		maxOpen: match[4] === ')',
		text,
	};
	if (Number.isNaN(range.min) || Number.isNaN(range.max))
		throw new Error(`field range ${text} has a bound that is not a number`);
	return range;
}

/** Whether every number of a value lies in a declared range. */
export function inRange(range, value) {
	const ok = (v) =>
		(range.minOpen ? v > range.min : v >= range.min) &&
		(range.maxOpen ? v < range.max : v <= range.max);
	if (typeof value === 'number') return ok(value);
	if (value && typeof value === 'object' && 'length' in value) {
		for (let i = 0; i < value.length; i++) if (!ok(value[i])) return false;
		return true;
	}
	return true;
}

/** X3DOM's CSS colours (a name, #hex, rgb()) for a colour field, or null when the text is numbers. */
function cssColor(text, width) {
	const first = text.trimStart().charCodeAt(0);
	if (
		(first >= 48 && first <= 57) ||
		first === 45 ||
		first === 46 ||
		first === 43 ||
		Number.isNaN(first)
	)
		return null;
	const rgba = parseCSSColor(text);
	return rgba ? rgba.slice(0, width) : null;
}

function parseBool(word, report, fallback) {
	const lower = word.toLowerCase();
	if (lower === 'true') return true;
	if (lower === 'false') return false;
	report(`'${word}' is not a boolean (true or false)`);
	return fallback;
}

function splitWords(text) {
	return text.split(/[\s,]+/).filter(Boolean);
}

/**
 * MFString in the XML encoding: `"a" "b \"quoted\""`, separated by white space or commas.
 * X3DOM and many files also write a single unquoted string (`url='a.png'`): taken whole.
 * @param {string} text
 * @param {(message: string) => void} [report]
 */
export function parseMFString(text, report = () => {}) {
	const trimmed = text.trim();
	if (trimmed === '') return [];
	if (trimmed[0] !== '"') return [trimmed];
	const strings = [];
	let i = 0;
	const n = trimmed.length;
	while (i < n) {
		const c = trimmed[i];
		if (c === '"') {
			let value = '';
			let j = i + 1;
			for (; j < n; j++) {
				const d = trimmed[j];
				if (d === '\\' && j + 1 < n) {
					value += trimmed[++j];
				} else if (d === '"') {
					break;
				} else {
					value += d;
				}
			}
			if (j >= n) report(`unterminated string in MFString`);
			strings.push(value);
			i = j + 1;
		} else if (c === ' ' || c === ',' || c === '\t' || c === '\n' || c === '\r') {
			i++;
		} else {
			let j = i;
			while (j < n && !/[\s,"]/.test(trimmed[j])) j++;
			report(`unquoted text '${trimmed.slice(i, j)}' in MFString`);
			strings.push(trimmed.slice(i, j));
			i = j;
		}
	}
	return strings;
}

/** SFImage: width height components, then width·height pixels as integers (often hex). */
function parseImage(text, start, end, report, fallback) {
	const values = scanNumbers(text, start, end, Float64Array, (token) =>
		report(`'${token}' is not a pixel value`),
	);
	const [width = 0, height = 0, components = 0] = values;
	const available = Math.max(0, values.length - 3);
	// The declared size is checked against the pixels given before anything is
	// allocated: 65535 × 65535 with three values is a lie, not a 17 GB image.
	const problems = [];
	if (!(Number.isInteger(width) && width >= 0 && Number.isInteger(height) && height >= 0))
		problems.push(`SFImage size ${width}×${height} is not two whole numbers ≥ 0`);
	else if (width * height !== available)
		problems.push(`SFImage ${width}×${height} needs ${width * height} pixels, found ${available}`);
	if (!(components >= 1 && components <= 4) && values.length > 0)
		problems.push(`SFImage components must be 1–4, not ${components}`);
	if (problems.length) {
		for (const problem of problems) report(`${problem}; the default image is used`);
		return fallback ?? { width: 0, height: 0, components: 0, pixels: new Uint32Array(0) };
	}
	const pixels = new Uint32Array(available);
	for (let i = 0; i < available; i++) pixels[i] = values[3 + i] >>> 0;
	return { width, height, components, pixels };
}
