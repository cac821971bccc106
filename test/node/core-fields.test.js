// Field parsing of the XML encoding: numbers, vectors, strings, booleans, images.
import { describe, expect, it } from 'vitest';
import { parseFieldValue, parseMFString, scanNumbers } from '@pointprops/x3d-loader/core';

const collect = () => {
	const messages = [];
	return { messages, report: (message) => messages.push(message) };
};

describe('scanNumbers', () => {
	it('reads decimals, signs, exponents and X3DOM separators exactly like Number()', () => {
		const tokens = [
			'0',
			'-0',
			'+4',
			'1',
			'-2.5',
			'3e2',
			'.5',
			'5.',
			'1E-3',
			'-7.25e+1',
			'0.000000000001',
			'123456789012345',
			'0.1',
			'6259243.17',
		];
		const text = `[${tokens.join(', ')}]\n\t`;
		const values = scanNumbers(text, 0, text.length, Float64Array);
		expect(Array.from(values)).toEqual(tokens.map(Number));
		expect(Object.is(values[1], -0)).toBe(true);
	});

	it('rounds like Number() for long mantissas and large exponents (slow path)', () => {
		const tokens = [
			'1.2345678901234567890',
			'9007199254740993',
			'1e300',
			'4.9e-324',
			'123.456e-30',
		];
		const text = tokens.join(' ');
		expect(Array.from(scanNumbers(text, 0, text.length, Float64Array))).toEqual(tokens.map(Number));
	});

	it('matches Number() on 10,000 random doubles', () => {
		const tokens = Array.from({ length: 10000 }, (_, i) =>
			String(Math.sin(i * 12.9898) * 43758.5453 * 10 ** ((i % 13) - 6)),
		);
		const text = tokens.join(' ');
		const values = scanNumbers(text, 0, text.length, Float64Array);
		let mismatches = 0;
		tokens.forEach((token, i) => {
			if (values[i] !== Number(token)) mismatches++;
		});
		expect(mismatches).toBe(0);
	});

	it('reads hex, inf and NaN, and reports bad tokens once with a count', () => {
		const bad = [];
		const text = '0x1F -0XfF inf -Infinity NaN abc 2 7e x';
		const values = scanNumbers(text, 0, text.length, Float64Array, (token, offset, count) =>
			bad.push([token, offset, count]),
		);
		expect(Array.from(values)).toEqual([31, -255, Infinity, -Infinity, NaN, NaN, 2, NaN, NaN]);
		expect(bad).toEqual([['abc', text.indexOf('abc'), 3]]);
	});

	it('reads only its range of a larger text', () => {
		const text = 'point="1 2 3" other="4"';
		expect(Array.from(scanNumbers(text, 7, 12, Int32Array))).toEqual([1, 2, 3]);
	});

	it('grows past its first guess of capacity', () => {
		const text = Array.from({ length: 5000 }, (_, i) => i).join(',');
		const values = scanNumbers(text, 0, text.length, Float32Array);
		expect(values.length).toBe(5000);
		expect(values[4999]).toBe(4999);
	});
});

describe('parseFieldValue', () => {
	it('parses MF vectors into typed arrays of the declared precision', () => {
		const { report, messages } = collect();
		const f = parseFieldValue('MFVec3f', '0 0 0, 1 2 3', report);
		expect(f).toBeInstanceOf(Float32Array);
		expect(Array.from(f)).toEqual([0, 0, 0, 1, 2, 3]);
		const d = parseFieldValue('MFVec3d', '6259243.17 1 2', report);
		expect(d).toBeInstanceOf(Float64Array);
		expect(d[0]).toBe(6259243.17);
		expect(parseFieldValue('MFInt32', '0 1 2 -1', report)).toEqual(Int32Array.from([0, 1, 2, -1]));
		expect(messages).toEqual([]);
	});

	it('drops a partial last vector of an MF field with a warning', () => {
		const { report, messages } = collect();
		expect(Array.from(parseFieldValue('MFVec3f', '1 2 3 4 5', report))).toEqual([1, 2, 3]);
		expect(messages[0]).toMatch(/5 numbers is not a whole number of MFVec3f values/);
	});

	it('repairs short SF vectors from the default, and uses the default for a non-number', () => {
		const { report, messages } = collect();
		expect(parseFieldValue('SFVec3f', '1 2', report, [7, 8, 9])).toEqual([1, 2, 9]);
		expect(parseFieldValue('SFColor', '1 x 0', report, [0.8, 0.8, 0.8])).toEqual([0.8, 0.8, 0.8]);
		expect(messages).toEqual([
			'expected 3 numbers for SFVec3f, found 2',
			"'x' is not a number; the default 0.8 0.8 0.8 is used",
		]);
	});

	it('holds colour components to [0,1]', () => {
		const { report, messages } = collect();
		expect(parseFieldValue('SFColor', '2 0 0', report, [0.8, 0.8, 0.8])).toEqual([0.8, 0.8, 0.8]);
		expect(parseFieldValue('MFColor', '1 0 0 0 3e38 0', report).length).toBe(0);
		expect(Array.from(parseFieldValue('MFColorRGBA', '1 0 0 0.5', report))).toEqual([1, 0, 0, 0.5]);
		expect(messages).toEqual([
			'colour component 2 is outside [0,1]; the default 0.8 0.8 0.8 is used',
			'colour component 3.0000000054977558e+38 is outside [0,1]; the default (empty) is used',
		]);
	});

	it('uses the default for values that are not finite in the field precision', () => {
		const { report, messages } = collect();
		expect(parseFieldValue('SFVec3f', '1 inf 0', report, [0, 0, 0])).toEqual([0, 0, 0]);
		expect(parseFieldValue('SFFloat', '1e39', report, 1)).toBe(1); // beyond single precision
		expect(parseFieldValue('SFDouble', '1e39', report, 1)).toBe(1e39);
		expect(parseFieldValue('SFTime', '1e400', report, 1)).toBe(1);
		expect(parseFieldValue('SFInt32', '3000000000', report, 0)).toBe(0);
		expect(parseFieldValue('MFVec3f', '0 0 0 1 NaN 1 -1e308 0 0', report).length).toBe(0);
		expect(parseFieldValue('MFInt32', '0 1 99999999999', report).length).toBe(0);
		expect(Array.from(parseFieldValue('MFDouble', '1e300 -1e300', report))).toEqual([
			1e300, -1e300,
		]);
		expect(messages).toEqual([
			"'inf' is not a finite single-precision number; the default 0 0 0 is used",
			"'1e+39' is not a finite single-precision number; the default 1 is used",
			"'1e400' is not a finite double-precision number; the default 1 is used",
			"'3000000000' is not a finite int32 number; the default 0 is used",
			"'NaN' is not a finite single-precision number (and 1 more); the default (empty) is used",
			"'99999999999' is not a finite int32 number; the default (empty) is used",
		]);
	});

	it('parses booleans in any case and rejects others', () => {
		const { report, messages } = collect();
		expect(parseFieldValue('SFBool', 'TRUE', report, false)).toBe(true);
		expect(parseFieldValue('SFBool', ' false ', report, true)).toBe(false);
		expect(parseFieldValue('SFBool', 'yes', report, true)).toBe(true);
		expect(messages).toEqual(["'yes' is not a boolean (true or false)"]);
		expect(parseFieldValue('MFBool', 'true FALSE,true', report)).toEqual([true, false, true]);
	});

	it('parses scalars, SFInt32 truncating', () => {
		const { report } = collect();
		expect(parseFieldValue('SFFloat', ' 0.25 ', report)).toBe(0.25);
		expect(parseFieldValue('SFInt32', '-1', report)).toBe(-1);
		expect(parseFieldValue('SFTime', '10', report)).toBe(10);
		expect(parseFieldValue('SFString', ' keep  spaces ', report)).toBe(' keep  spaces ');
	});

	it('parses SFImage with hex pixels', () => {
		const { report, messages } = collect();
		const image = parseFieldValue('SFImage', '2 1 3 0xFF0000 0x00FF00', report);
		expect(image.width).toBe(2);
		expect(image.height).toBe(1);
		expect(image.components).toBe(3);
		expect(Array.from(image.pixels)).toEqual([0xff0000, 0x00ff00]);
		// A declared size that the pixels do not fill is not allocated: the default image instead.
		const lie = parseFieldValue('SFImage', '65535 65535 4 0xFF0000', report);
		expect(lie.pixels.length).toBe(0);
		expect(messages).toEqual([
			'SFImage 65535×65535 needs 4294836225 pixels, found 1; the default image is used',
		]);
	});
});

describe('parseMFString', () => {
	it('reads quoted lists with escapes, and a bare string whole', () => {
		expect(parseMFString('"a.png" "b c.png"')).toEqual(['a.png', 'b c.png']);
		expect(parseMFString('"say \\"hi\\"", "back\\\\slash"')).toEqual(['say "hi"', 'back\\slash']);
		expect(parseMFString('texture.png')).toEqual(['texture.png']);
		expect(parseMFString('  ')).toEqual([]);
		expect(parseMFString('"POINTS"')).toEqual(['POINTS']);
	});

	it('reports an unterminated string', () => {
		const messages = [];
		expect(parseMFString('"a" "b', (m) => messages.push(m))).toEqual(['a', 'b']);
		expect(messages).toEqual(['unterminated string in MFString']);
	});
});
