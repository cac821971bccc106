// A cheap pre-pass over the source text, before fast-xml-parser sees it.
//
// It does three things the parser cannot:
//  - finds the X3D in an HTML page (the first <x3d> element, or all of them),
//    so that the surrounding HTML and scripts never reach an XML parser;
//  - tags every start tag with its source offset (the attribute `x3d-src`),
//    because the parser's output carries no positions and warnings must name
//    line and column;
//  - lifts long attribute values (the MF arrays of a point cloud, megabytes
//    each) out of the text and leaves a reference, so the parser handles a
//    small document and the number scanner reads the values straight from the
//    original string.
// It also quotes HTML's unquoted attribute values and closes HTML void elements.

/** Attribute values longer than this are lifted out of the text the parser sees. */
export const LONG_VALUE = 512;

/** Element nesting the pre-pass lets through by default; deeper elements are left out (the parsers recurse). */
export const MAX_DEPTH = 256;

/** Elements read from one file by default: later ones are left out before any parser sees them. */
export const MAX_ELEMENTS = 100_000;

/** Attribute carrying a start tag's source offset. */
export const SOURCE_ATTRIBUTE = 'x3d-src';
/** Prefix of the placeholder value for a lifted attribute value. */
export const SPAN_PREFIX = '\u0001span:';

const HTML_VOID = new Set([
	'img',
	'br',
	'hr',
	'input',
	'meta',
	'link',
	'source',
	'area',
	'base',
	'col',
	'embed',
	'param',
	'track',
	'wbr',
]);
const RAW_TEXT = new Set(['script', 'style']);

export class SourceText {
	/**
	 * @param {string} text  the whole document
	 * @param {{ url?: string, allScenes?: boolean, maxDepth?: number, maxElements?: number }} [options]
	 *   maxDepth: elements nested deeper are left out here, before any parser (fast-xml-parser
	 *   and the tree reader recurse, and overflow the stack around 1,500 levels)
	 *   maxElements: elements after this many (in document order) are left out here with what
	 *   they hold: the parse's time and memory are bounded as the build's are
	 */
	constructor(
		text,
		{ url = '', allScenes = false, maxDepth = MAX_DEPTH, maxElements = MAX_ELEMENTS } = {},
	) {
		if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
		this.text = text;
		this.url = url;
		/** Original offsets of start tags; index = the value of the x3d-src attribute. */
		this.tagOffsets = [];
		/** Lifted attribute values: [start, end) in `text`, and whether it holds entities. */
		this.spans = [];
		/** Repairs made to a page's markup: { offset, message }. */
		this.repairs = [];
		this.maxDepth = maxDepth;
		/** Elements left out for nesting deeper than maxDepth: the first one's offset, and how many. */
		this.tooDeep = { offset: -1, count: 0 };
		this.maxElements = maxElements;
		/** Start tags read so far. */
		this.elements = 0;
		/** Elements left out past maxElements (each with what it holds): the first one's offset, and how many. */
		this.tooMany = { offset: -1, count: 0 };
		/** Pairs (compact offset, original offset) at each tag, for mapping parser errors back. */
		this.compactMarks = [];
		this.lineStarts = null;
		this.nextAmpersand = -1;
		this.nextControl = -1;
		// A document whose root element is not <X3D> is a page holding X3D (HTML, XHTML).
		const root = rootElementName(text);
		this.isPage = root !== '' && root.toLowerCase() !== 'x3d';
		this.regions = this.isPage ? findX3DElements(text, allScenes) : [[0, text.length]];
		const pieces = [];
		this.compactLength = 0;
		for (const [start, end] of this.regions) this.#compact(start, end, pieces);
		this.compact = pieces.join('');
	}

	/** 1-based line and column of an offset in the original text. */
	position(offset) {
		if (!this.lineStarts) this.lineStarts = indexLines(this.text);
		const starts = this.lineStarts;
		let lo = 0;
		let hi = starts.length - 1;
		while (lo < hi) {
			const mid = (lo + hi + 1) >> 1;
			if (starts[mid] <= offset) lo = mid;
			else hi = mid - 1;
		}
		return { line: lo + 1, column: offset - starts[lo] + 1 };
	}

	/** Source position of the start tag numbered `tagIndex` (the x3d-src attribute). */
	tagPosition(tagIndex) {
		const offset = this.tagOffsets[tagIndex];
		return offset === undefined ? undefined : this.position(offset);
	}

	/** Maps a line/column in the compact text (as the parser reports them) to the original text. */
	originalPosition(line, column) {
		// The validator leaves the position out for some errors: the end of the text then.
		if (!Number.isFinite(line) || !Number.isFinite(column)) return this.position(this.text.length);
		let offset = 0;
		for (let l = 1; l < line; l++) {
			const next = this.compact.indexOf('\n', offset);
			if (next < 0) break;
			offset = next + 1;
		}
		offset += column - 1;
		const marks = this.compactMarks;
		let best = 0;
		for (let i = 0; i < marks.length; i += 2) {
			if (marks[i] <= offset) best = i;
			else break;
		}
		if (marks.length === 0) return this.position(Math.min(offset, this.text.length));
		return this.position(Math.min(marks[best + 1] + (offset - marks[best]), this.text.length));
	}

	/** The raw text of a lifted value, entity-decoded. */
	spanText(index) {
		const [start, end, hasEntity] = this.spans[index];
		const raw = this.text.slice(start, end);
		return hasEntity ? decodeEntities(raw) : raw;
	}

	// The next '&' at or after `offset`; searches move forward only, so all of them cost one pass.
	#ampersandAfter(offset) {
		if (this.nextAmpersand !== Infinity && this.nextAmpersand < offset) {
			const at = this.text.indexOf('&', offset);
			this.nextAmpersand = at < 0 ? Infinity : at;
		}
		return this.nextAmpersand;
	}

	// The next U+0001 at or after `offset`, searched forward only like #ampersandAfter.
	#controlAfter(offset) {
		if (this.nextControl !== Infinity && this.nextControl < offset) {
			const at = this.text.indexOf('\u0001', offset);
			this.nextControl = at < 0 ? Infinity : at;
		}
		return this.nextControl;
	}

	// Whether text[start, end) holds a character reference (`&#`), which could spell U+0001.
	#referenceIn(start, end) {
		for (let at = this.#ampersandAfter(start); at < end; at = this.text.indexOf('&', at + 1)) {
			if (at < 0) return false;
			if (this.text.charCodeAt(at + 1) === 35 /* # */) return true;
		}
		return false;
	}

	#compact(start, end, pieces) {
		const text = this.text;
		/** Names of the elements open at this point (pages only: they are made well-formed). */
		const open = [];
		/** Elements open at this point (in XML; a page's are `open`). */
		let depth = 0;
		let i = start;
		let copied = start;
		const emit = (piece) => {
			pieces.push(piece);
			this.compactLength += piece.length;
		};
		const flushTo = (offset) => {
			if (offset > copied) emit(text.slice(copied, offset));
		};
		while (i < end) {
			const lt = text.indexOf('<', i);
			if (lt < 0 || lt >= end) break;
			if (text.startsWith('<!--', lt)) {
				flushTo(lt);
				const close = text.indexOf('-->', lt + 4);
				i = copied = close < 0 ? end : close + 3;
				continue;
			}
			if (text.startsWith('<![CDATA[', lt)) {
				const close = text.indexOf(']]>', lt + 9);
				i = close < 0 ? end : close + 3;
				continue; // copied verbatim with the text around it
			}
			if (text.startsWith('<?', lt)) {
				flushTo(lt);
				const close = text.indexOf('?>', lt + 2);
				i = copied = close < 0 ? end : close + 2;
				continue;
			}
			if (text.startsWith('<!', lt)) {
				flushTo(lt);
				i = copied = skipDeclaration(text, lt, end);
				continue;
			}
			if (text.charCodeAt(lt + 1) === 47 /* / */) {
				const close = text.indexOf('>', lt + 2);
				const tagEnd = close < 0 ? end : close + 1;
				if (this.isPage) {
					flushTo(lt);
					emit(this.#pageEndTag(text.slice(lt + 2, tagEnd - 1).trim(), lt, open));
					copied = tagEnd;
				} else if (depth > 0) depth--; // XML: end tags are copied verbatim; the validator judges them
				i = tagEnd;
				continue;
			}
			if (!isNameStart(text.charCodeAt(lt + 1))) {
				// A bare '<' in text: HTML tolerates it, XML does not; escape it for the parser.
				flushTo(lt);
				emit('&lt;');
				i = copied = lt + 1;
				continue;
			}
			flushTo(lt);
			this.compactMarks.push(this.compactLength, lt);
			const tag = this.#startTag(lt, end);
			if (++this.elements > this.maxElements) {
				if (this.tooMany.count++ === 0) this.tooMany.offset = lt;
				i = copied = tag.selfClosing ? tag.end : this.#skipElement(tag.end, end);
				this.compactMarks.push(this.compactLength, i);
				continue;
			}
			if (!tag.selfClosing && (this.isPage ? open.length : depth) >= this.maxDepth) {
				// Too deep: the element and its content are left out (one warning says how many).
				if (this.tooDeep.count++ === 0) this.tooDeep.offset = lt;
				i = copied = this.#skipElement(tag.end, end);
				this.compactMarks.push(this.compactLength, i);
				continue;
			}
			if (!tag.selfClosing) depth++;
			emit(tag.markup);
			if (!tag.selfClosing) open.push(tag.name);
			this.compactMarks.push(this.compactLength, tag.end); // the rewritten tag is longer: re-anchor after it
			i = copied = tag.end;
			if (this.isPage && RAW_TEXT.has(tag.lowerName) && !tag.selfClosing) {
				// Script and style bodies are text, whatever they contain.
				const closeAt = indexOfCaseless(text, `</${tag.lowerName}`, i, end);
				const bodyEnd = closeAt < 0 ? end : closeAt;
				// One CDATA section holds the body, whatever CDATA markers it had (closed or not).
				const body = text.slice(i, bodyEnd).replaceAll('<![CDATA[', '').replaceAll(']]>', '');
				if (body.trim() !== '') emit(`<![CDATA[${body}]]>`);
				i = copied = bodyEnd;
			}
		}
		flushTo(end);
		// A page may leave elements open at the end of its <x3d>: close them, as HTML does.
		if (this.isPage) emit(this.#pageEndTag(null, end, open));
	}

	/** Past the end of an element whose start tag ends at `i`: its content is skipped, nested or not. */
	#skipElement(i, end) {
		const text = this.text;
		let depth = 1;
		const past = (closing, from) => {
			const close = text.indexOf(closing, from);
			return close < 0 ? end : close + closing.length;
		};
		while (i < end) {
			const lt = text.indexOf('<', i);
			if (lt < 0 || lt >= end) return end;
			if (text.startsWith('<!--', lt)) i = past('-->', lt + 4);
			else if (text.startsWith('<![CDATA[', lt)) i = past(']]>', lt + 9);
			else if (text.startsWith('<?', lt)) i = past('?>', lt + 2);
			else if (text.startsWith('<!', lt)) i = skipDeclaration(text, lt, end);
			else if (text.charCodeAt(lt + 1) === 47 /* / */) {
				i = past('>', lt + 2);
				if (--depth === 0) return i;
			} else if (!isNameStart(text.charCodeAt(lt + 1))) i = lt + 1;
			else {
				let j = lt + 1;
				while (j < end && !isTagNameEnd(text.charCodeAt(j))) j++;
				const name = text.slice(lt + 1, j).toLowerCase();
				let quote = 0;
				for (; j < end; j++) {
					const c = text.charCodeAt(j);
					if (quote) {
						if (c === quote) quote = 0;
					} else if (c === 34 || c === 39) quote = c;
					else if (c === 62) break;
				}
				const selfClosing = text.charCodeAt(j - 1) === 47 || (this.isPage && HTML_VOID.has(name));
				if (!selfClosing) depth++;
				i = j + 1;
			}
		}
		return end;
	}

	/**
	 * An end tag in a page, made well-formed the way HTML parsers do: a stray end
	 * tag (no such element open) is dropped, and one that closes an outer element
	 * first closes the elements still open inside it. `name` null closes all.
	 */
	#pageEndTag(name, offset, open) {
		const lower = name?.toLowerCase();
		let depth = open.length - 1;
		if (name !== null) while (depth >= 0 && open[depth].toLowerCase() !== lower) depth--;
		else depth = 0;
		if (depth < 0) {
			this.repairs.push({ offset, message: `stray </${name}> ignored (no <${name}> is open)` });
			return '';
		}
		const closing = open.splice(depth);
		if (name !== null && closing.length > 1) {
			this.repairs.push({
				offset,
				message: `</${name}> also closes ${closing
					.slice(1)
					.map((n) => `<${n}>`)
					.join(', ')}`,
			});
		}
		return closing
			.reverse()
			.map((n) => `</${n}>`)
			.join('');
	}

	#startTag(lt, end) {
		const text = this.text;
		let i = lt + 1;
		while (i < end && !isTagNameEnd(text.charCodeAt(i))) i++;
		const name = text.slice(lt + 1, i);
		const index = this.tagOffsets.length;
		this.tagOffsets.push(lt);
		let markup = `<${name} ${SOURCE_ATTRIBUTE}="${index}"`;
		let selfClosing = false;
		for (;;) {
			while (i < end && isSpace(text.charCodeAt(i))) i++;
			if (i >= end) break;
			const c = text.charCodeAt(i);
			if (c === 62 /* > */) {
				i++;
				break;
			}
			if (c === 47 /* / */) {
				i++;
				if (text.charCodeAt(i) === 62) {
					selfClosing = true;
					i++;
					break;
				}
				continue;
			}
			const nameStart = i;
			while (i < end && !isAttributeNameEnd(text.charCodeAt(i))) i++;
			if (i === nameStart) {
				i++; // a stray character, e.g. a quote; skip it
				continue;
			}
			const attribute = text.slice(nameStart, i);
			while (i < end && isSpace(text.charCodeAt(i))) i++;
			if (text.charCodeAt(i) !== 61 /* = */) {
				markup += ` ${attribute}=""`; // HTML boolean attribute
				continue;
			}
			i++;
			while (i < end && isSpace(text.charCodeAt(i))) i++;
			const quote = text.charCodeAt(i);
			let valueStart;
			let valueEnd;
			if (quote === 34 || quote === 39) {
				valueStart = i + 1;
				valueEnd = text.indexOf(quote === 34 ? '"' : "'", valueStart);
				if (valueEnd < 0 || valueEnd > end) valueEnd = end;
				i = valueEnd + 1;
			} else {
				valueStart = i;
				while (i < end && !isSpace(text.charCodeAt(i)) && text.charCodeAt(i) !== 62) i++;
				valueEnd = i;
			}
			// Values holding U+0001 (written, or as a character reference) are lifted too, so
			// that a value beginning with SPAN_PREFIX is always one of ours.
			if (
				valueEnd - valueStart > LONG_VALUE ||
				this.#controlAfter(valueStart) < valueEnd ||
				this.#referenceIn(valueStart, valueEnd)
			) {
				this.spans.push([valueStart, valueEnd, this.#ampersandAfter(valueStart) < valueEnd]);
				markup += ` ${attribute}="${SPAN_PREFIX}${this.spans.length - 1}"`;
			} else {
				let value = text.slice(valueStart, valueEnd);
				if (value.includes('"')) value = value.replaceAll('"', '&quot;');
				if (value.includes('<')) value = value.replaceAll('<', '&lt;');
				markup += ` ${attribute}="${value}"`;
			}
		}
		const lowerName = name.toLowerCase();
		if (!selfClosing && this.isPage && HTML_VOID.has(lowerName)) selfClosing = true;
		markup += selfClosing ? '/>' : '>';
		return { markup, end: i, name, lowerName, selfClosing };
	}
}

/** The name of the document's first element, skipping the prolog. */
function rootElementName(text) {
	// Past what the prolog opens (a PI, a comment), or the text's end when it is not closed.
	const after = (lt, opening, closing) => {
		const close = text.indexOf(closing, lt + opening);
		return close < 0 ? text.length : close + closing.length;
	};
	let i = 0;
	while (i < text.length) {
		const lt = text.indexOf('<', i);
		if (lt < 0) return '';
		if (text.startsWith('<?', lt)) {
			i = after(lt, 2, '?>');
		} else if (text.startsWith('<!--', lt)) {
			i = after(lt, 4, '-->');
		} else if (text.startsWith('<!', lt)) {
			i = skipDeclaration(text, lt, text.length);
		} else {
			let j = lt + 1;
			while (j < text.length && !isTagNameEnd(text.charCodeAt(j))) j++;
			return text.slice(lt + 1, j);
		}
	}
	return '';
}

/** [start, end) of each <x3d …>…</x3d> element of a page (case-insensitive), outside comments and scripts. */
function findX3DElements(text, all) {
	const regions = [];
	let i = 0;
	while (i < text.length) {
		const at = indexOfCaseless(text, '<x3d', i, text.length);
		if (at < 0) break;
		const after = text.charCodeAt(at + 4);
		if (!(isSpace(after) || after === 62 || after === 47)) {
			i = at + 4;
			continue;
		}
		if (insideCommentOrScript(text, at)) {
			i = at + 4;
			continue;
		}
		const close = indexOfCaseless(text, '</x3d', at, text.length);
		const end = close < 0 ? text.length : text.indexOf('>', close) + 1 || text.length;
		regions.push([at, end]);
		if (!all) break;
		i = end;
	}
	return regions;
}

function insideCommentOrScript(text, offset) {
	const comment = text.lastIndexOf('<!--', offset);
	if (comment >= 0 && text.indexOf('-->', comment) > offset) return true;
	const head = text.slice(0, offset).toLowerCase();
	const script = head.lastIndexOf('<script');
	return script >= 0 && head.indexOf('</script', script) < 0;
}

function skipDeclaration(text, lt, end) {
	// <!DOCTYPE …> may hold an internal subset in brackets.
	let depth = 0;
	for (let i = lt + 2; i < end; i++) {
		const c = text.charCodeAt(i);
		if (c === 91) depth++;
		else if (c === 93) depth--;
		else if (c === 62 && depth <= 0) return i + 1;
	}
	return end;
}

function indexOfCaseless(text, needle, from, end) {
	const lower = needle.toLowerCase();
	const upper = needle.toUpperCase();
	let i = from;
	while (i < end) {
		const a = text.indexOf(lower[0], i);
		const b = text.indexOf(upper[0], i);
		const at = a < 0 ? b : b < 0 ? a : Math.min(a, b);
		if (at < 0 || at >= end) return -1;
		if (text.substr(at, needle.length).toLowerCase() === lower) return at;
		i = at + 1;
	}
	return -1;
}

function indexLines(text) {
	const starts = [0];
	let i = text.indexOf('\n');
	while (i >= 0) {
		starts.push(i + 1);
		i = text.indexOf('\n', i + 1);
	}
	return Int32Array.from(starts);
}

const ENTITIES = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/** XML's predefined entities and character references. */
export function decodeEntities(text) {
	return text.replace(/&(#x[0-9a-f]+|#[0-9]+|[a-z]+);/gi, (whole, name) => {
		if (name[0] === '#') {
			const code =
				name[1] === 'x' || name[1] === 'X'
					? parseInt(name.slice(2), 16)
					: parseInt(name.slice(1), 10);
			// Beyond Unicode (&#x110000;) or NUL: the replacement character, as HTML does.
			return code > 0 && code <= 0x10ffff ? String.fromCodePoint(code) : '\ufffd';
		}
		return ENTITIES[name] ?? whole;
	});
}

function isSpace(c) {
	return c === 32 || c === 9 || c === 10 || c === 13 || c === 12;
}
function isNameStart(c) {
	return (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c === 58 || c > 127;
}
function isTagNameEnd(c) {
	return isSpace(c) || c === 62 || c === 47 || Number.isNaN(c);
}
function isAttributeNameEnd(c) {
	return isSpace(c) || c === 61 || c === 62 || c === 47 || c === 34 || c === 39;
}
