// FontStyle's fields read once, checked against their ranges (19775-1, 15.4.1),
// with a warning for each value that is out of range or not an X3D enumerant.
import { JUSTIFY } from './layout.js';

const STYLES = ['PLAIN', 'BOLD', 'ITALIC', 'BOLDITALIC'];

/**
 * @param {import('../../core/node.js').X3DNode | null} fontStyle  Text's fontStyle (null: X3D's defaults)
 * @param {{ warn: (node: object, message: string, where?: object) => void }} context
 * @returns {import('./layout.js').TextStyle & { family: string[], style: string, node: object | null }}
 */
export function readFontStyle(fontStyle, context) {
	const node = fontStyle && fontStyle.type === 'FontStyle' ? fontStyle : null;
	if (fontStyle && !node)
		context.warn(
			fontStyle,
			`${fontStyle.type} is not a supported font style; FontStyle's defaults are used`,
		);
	const f = node ? node.fields : DEFAULTS;
	const warn = (field, message) => context.warn(node, message, { field });

	let size = f.size;
	if (!(size > 0)) {
		warn('size', `size ${size} is not greater than 0; 1 is used`);
		size = 1;
	}
	let spacing = f.spacing;
	if (!(spacing >= 0)) {
		warn('spacing', `spacing ${spacing} is negative; 1 is used`);
		spacing = 1;
	}
	let style = String(f.style).trim().toUpperCase() || 'PLAIN';
	if (!STYLES.includes(style)) {
		warn('style', `style "${f.style}" is not one of ${STYLES.join(', ')}; PLAIN is used`);
		style = 'PLAIN';
	}
	return {
		size,
		spacing,
		horizontal: f.horizontal !== false,
		leftToRight: f.leftToRight !== false,
		topToBottom: f.topToBottom !== false,
		justify: readJustify(f.justify, warn),
		family: f.family.length ? [...f.family] : ['SERIF'],
		style,
		node,
	};
}

const DEFAULTS = {
	size: 1,
	spacing: 1,
	style: 'PLAIN',
	horizontal: true,
	leftToRight: true,
	topToBottom: true,
	justify: ['BEGIN'],
	family: ['SERIF'],
};

/**
 * justify: [major, minor]; a missing or empty value is its default (BEGIN, FIRST).
 * X3DOM pages also write both in one unquoted value (`justify='MIDDLE MIDDLE'`).
 * @returns {[string, string]}
 */
function readJustify(values, warn) {
	let list = [...values];
	if (list.length === 1 && /\s/.test(list[0].trim())) list = list[0].trim().split(/\s+/);
	if (list.length > 2) warn('justify', `justify has ${list.length} values; the first two are used`);
	const defaults = ['BEGIN', 'FIRST'];
	const [major, minor] = defaults.map((fallback, i) => {
		const value = (list[i] ?? '').trim().replace(/^"|"$/g, '').toUpperCase();
		if (value === '') return fallback;
		if (JUSTIFY.includes(value)) return value;
		warn(
			'justify',
			`justify "${list[i]}" is not one of ${JUSTIFY.join(', ')}; ${fallback} is used`,
		);
		return fallback;
	});
	return [major, minor];
}
