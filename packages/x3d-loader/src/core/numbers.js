// A hand-written scanner for the numbers of MF fields. Millions of values go
// through here (a 1 M point PointSet is ~6 M numbers), so it walks char codes
// once, allocates no per-number objects and grows one typed array.

const POW10 = [
	1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17,
	1e18, 1e19, 1e20, 1e21, 1e22,
];

const COMMA = 44;
const PLUS = 43;
const MINUS = 45;
const DOT_MINUS_ZERO = 46 - 48;
const CLOSE_BRACKET = 93;

/**
 * Scans the numbers in `text[start, end)` into a typed array. Separators are
 * white space (any code ≤ 32), commas and X3DOM's '[' ']'.
 * Decimals without exponent and with ≤ 15 digits take the exact fast path (an
 * integer mantissa, then one correctly rounded division by a power of ten);
 * anything else (exponents, long mantissas, hex, NaN, Infinity) goes through
 * Number() on the token. Tokens that are not numbers become NaN and are
 * reported once, with their count, through `onBadToken`. Values that are not
 * finite in the array's type (NaN, inf, 1e400, 1e39 for Float32Array, an
 * integer outside int32 for Int32Array) are kept as they are and reported once,
 * with their count, through `onNonFinite`: the field parser decides what to do.
 * Only the slow path (and, for Int32Array, long integers) can produce them, so
 * the check costs nothing on the usual decimals.
 *
 * @param {string} text
 * @param {number} start
 * @param {number} end  the character at `end` must not continue a number (a closing quote, or the string's end)
 * @param {Float32ArrayConstructor | Float64ArrayConstructor | Int32ArrayConstructor} ArrayType
 * @param {(token: string, offset: number, count: number) => void} [onBadToken]
 * @param {(token: string, offset: number, count: number) => void} [onNonFinite]
 * @returns {Float32Array | Float64Array | Int32Array}
 */
export function scanNumbers(text, start, end, ArrayType, onBadToken, onNonFinite) {
	// Capacity from the density of numbers in a sample of the text, so that big
	// arrays are allocated once at about their size (growth and trimming copy).
	let capacity = estimateCount(text, start, end);
	let out = new ArrayType(capacity);
	let count = 0;
	let badTokens = 0;
	let firstBad = -1;
	let nonFinite = 0;
	let firstNonFinite = -1;
	const isInt32 = ArrayType === Int32Array;
	// The digit loops below need no bounds checks because the character at `end`
	// is never a digit. Past the string charCodeAt gives NaN, and NaN >>> 0 is 0,
	// which looks like a digit: so a value that ends the string gets a sentinel.
	if (end >= text.length) text += ' ';
	let i = start;
	scan: while (i < end) {
		let c = text.charCodeAt(i);
		while (c <= 32 || c === COMMA || c === 91 || c === CLOSE_BRACKET) {
			if (++i >= end) break scan;
			c = text.charCodeAt(i);
		}
		const tokenStart = i;
		const negative = c === MINUS;
		if (negative || c === PLUS) c = text.charCodeAt(++i);
		let mantissa = 0;
		let digits = 0;
		let d = c - 48;
		while (d >>> 0 < 10) {
			mantissa = mantissa * 10 + d;
			digits++;
			d = text.charCodeAt(++i) - 48;
		}
		let fractionDigits = 0;
		if (d === DOT_MINUS_ZERO) {
			d = text.charCodeAt(++i) - 48;
			const fractionStart = i;
			while (d >>> 0 < 10) {
				mantissa = mantissa * 10 + d;
				d = text.charCodeAt(++i) - 48;
			}
			fractionDigits = i - fractionStart;
			digits += fractionDigits;
		}
		c = d + 48;
		let value;
		if (digits > 0 && digits <= 15 && (i >= end || c <= 32 || c === COMMA || c === CLOSE_BRACKET)) {
			value = fractionDigits === 0 ? mantissa : mantissa / POW10[fractionDigits];
			if (negative) value = -value;
			if (isInt32 && digits > 9 && (value > 2147483647 || value < -2147483648) && nonFinite++ === 0)
				firstNonFinite = tokenStart;
		} else {
			while (i < end) {
				const e = text.charCodeAt(i);
				if (e <= 32 || e === COMMA || e === CLOSE_BRACKET) break;
				i++;
			}
			const token = text.slice(tokenStart, i);
			value = Number(token);
			let bad = false;
			if (Number.isNaN(value)) {
				value = parseSpecial(token);
				bad = Number.isNaN(value) && !/^[+-]?nan$/i.test(token);
				if (bad && badTokens++ === 0) firstBad = tokenStart;
			}
			if (!bad && !fitsIn(ArrayType, value) && nonFinite++ === 0) firstNonFinite = tokenStart;
		}
		if (count === capacity) {
			capacity = Math.ceil(capacity * 1.5) + 16;
			const grown = new ArrayType(capacity);
			grown.set(out);
			out = grown;
		}
		out[count++] = value;
	}
	if (badTokens > 0 && onBadToken) {
		onBadToken(tokenAt(text, firstBad, end), firstBad, badTokens);
	}
	if (nonFinite > 0 && onNonFinite)
		onNonFinite(tokenAt(text, firstNonFinite, end), firstNonFinite, nonFinite);
	// Trim: a copy only when the slack is worth giving back (over 1/8, or small arrays).
	if (count === capacity) return out;
	const slack = capacity - count;
	return slack > 64 && slack * 8 > capacity ? out.slice(0, count) : out.subarray(0, count);
}

/** Whether `value` is finite once stored in an array of `ArrayType` (int32: an integer in range). */
function fitsIn(ArrayType, value) {
	if (ArrayType === Float32Array) return Number.isFinite(Math.fround(value));
	if (ArrayType === Int32Array) return value >= -2147483648 && value < 2147483648;
	return Number.isFinite(value);
}

function tokenAt(text, start, end) {
	let i = start;
	while (i < end && text.charCodeAt(i) > 32 && text.charCodeAt(i) !== COMMA) i++;
	return text.slice(start, i);
}

const SAMPLE = 4096;

/** Numbers in `text[start, end)`, estimated from the first SAMPLE characters (+3%). */
function estimateCount(text, start, end) {
	const length = end - start;
	if (length <= SAMPLE) return (length >> 1) + 1;
	let tokens = 0;
	let inToken = false;
	for (let i = start; i < start + SAMPLE; i++) {
		const c = text.charCodeAt(i);
		const separator = c <= 32 || c === COMMA || c === 91 || c === CLOSE_BRACKET;
		if (!separator && !inToken) tokens++;
		inToken = !separator;
	}
	return Math.ceil((tokens / SAMPLE) * length * 1.03) + 16;
}

function parseSpecial(token) {
	const lower = token.toLowerCase();
	if (lower === 'inf' || lower === '+inf' || lower === 'infinity' || lower === '+infinity')
		return Infinity;
	if (lower === '-inf' || lower === '-infinity') return -Infinity;
	if (/^[+-]?0x[0-9a-f]+$/i.test(token)) {
		const negative = token[0] === '-';
		const magnitude = parseInt(token.replace(/^[+-]?0x/i, ''), 16);
		return negative ? -magnitude : magnitude;
	}
	return Number(token); // NaN for anything else
}
