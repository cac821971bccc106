// A hand-written scanner for the numbers of MF fields. Millions of values go
// through here (a 1 M point PointSet is ~6 M numbers), so it walks char codes
// once, allocates no per-number objects and grows one typed array.

const POW10 = [
	1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17,
	1e18, 1e19, 1e20, 1e21, 1e22,
];

const SPACE = 32;
const COMMA = 44;
const PLUS = 43;
const MINUS = 45;
const DOT = 46;
const ZERO = 48;
const NINE = 57;
const LOWER_E = 101;
const UPPER_E = 69;

/** A separator in X3D's XML encoding: white space or commas (X3DOM also writes '[' ']'). */
function isSeparator(c) {
	return c === SPACE || c === COMMA || (c >= 9 && c <= 13) || c === 91 || c === 93;
}

/**
 * Scans the numbers in `text[start, end)` into a typed array.
 * Integers and decimals with ≤ 15 digits and |exponent| ≤ 22 take
 * the exact fast path (one correctly rounded multiply or divide); anything else
 * (long mantissas, hex, NaN, Infinity) goes through Number() on the token.
 * Tokens that are not numbers become NaN and are reported once through `onBadToken`.
 *
 * @param {string} text
 * @param {number} start
 * @param {number} end  the character at `end` must not continue a number (a closing quote, or the string's end)
 * @param {Float32ArrayConstructor | Float64ArrayConstructor | Int32ArrayConstructor} ArrayType
 * @param {(token: string, offset: number, count: number) => void} [onBadToken]
 * @returns {Float32Array | Float64Array | Int32Array}
 */
export function scanNumbers(text, start, end, ArrayType, onBadToken) {
	// Every number takes at least two characters with its separator.
	let capacity = Math.min(Math.max(16, ((end - start) >> 3) + 16), ((end - start + 1) >> 1) + 1);
	let out = new ArrayType(capacity);
	let count = 0;
	let badTokens = 0;
	let firstBad = -1;
	let i = start;
	while (i < end) {
		let c = text.charCodeAt(i);
		if (isSeparator(c)) {
			i++;
			continue;
		}
		// The digit loops need no bounds check: the character at `end` is a
		// closing quote or past the string (NaN), neither of which is a digit.
		const tokenStart = i;
		const negative = c === MINUS;
		if (negative || c === PLUS) c = text.charCodeAt(++i);
		let mantissa = 0;
		let digits = 0;
		let scale = 0;
		while (c >= ZERO && c <= NINE) {
			mantissa = mantissa * 10 + (c - ZERO);
			digits++;
			c = text.charCodeAt(++i);
		}
		if (c === DOT) {
			c = text.charCodeAt(++i);
			while (c >= ZERO && c <= NINE) {
				mantissa = mantissa * 10 + (c - ZERO);
				digits++;
				scale--;
				c = text.charCodeAt(++i);
			}
		}
		let wellFormed = digits > 0;
		if (wellFormed && (c === LOWER_E || c === UPPER_E)) {
			c = text.charCodeAt(++i);
			const expNegative = c === MINUS;
			if (expNegative || c === PLUS) c = text.charCodeAt(++i);
			let exponent = 0;
			let expDigits = 0;
			while (c >= ZERO && c <= NINE) {
				if (exponent < 100000) exponent = exponent * 10 + (c - ZERO);
				expDigits++;
				c = text.charCodeAt(++i);
			}
			wellFormed = expDigits > 0;
			scale += expNegative ? -exponent : exponent;
		}
		let value;
		if (wellFormed && (i >= end || isSeparator(c))) {
			if (digits <= 15 && scale >= -22 && scale <= 22) {
				value = scale < 0 ? mantissa / POW10[-scale] : mantissa * POW10[scale];
				if (negative) value = -value;
			} else {
				value = Number(text.slice(tokenStart, i));
			}
		} else {
			// Not a plain decimal: read to the next separator and let Number() decide (0x1F, NaN, inf).
			while (i < end && !isSeparator(text.charCodeAt(i))) i++;
			const token = text.slice(tokenStart, i);
			value = parseSpecial(token);
			if (Number.isNaN(value) && !/^[+-]?nan$/i.test(token)) {
				if (badTokens++ === 0) firstBad = tokenStart;
			}
		}
		if (count === capacity) {
			capacity *= 2;
			const grown = new ArrayType(capacity);
			grown.set(out);
			out = grown;
		}
		out[count++] = value;
	}
	if (badTokens > 0 && onBadToken) {
		let tokenEnd = firstBad;
		while (tokenEnd < end && !isSeparator(text.charCodeAt(tokenEnd))) tokenEnd++;
		onBadToken(text.slice(firstBad, tokenEnd), firstBad, badTokens);
	}
	// Trim: a copy only when the slack is worth giving back.
	if (count === capacity) return out;
	return capacity - count > 64 ? out.slice(0, count) : out.subarray(0, count);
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
