// X3D text (XML, or HTML/XHTML pages with <x3d> elements) to a tree of X3DNodes,
// with every field parsed by its declared type. Knows nothing of three.js.
import { XMLParser, XMLValidator } from 'fast-xml-parser';
import { inRange, isNodeType, parseFieldValue } from './fields.js';
import { Diagnostics, X3DLoadError } from './diagnostics.js';
import { X3DNode } from './node.js';
import { NodeRegistry } from './registry.js';
import { SOURCE_ATTRIBUTE, SPAN_PREFIX, SourceText } from './source.js';

const ATTRIBUTES = ':@';

/** Attributes of the XML and HTML encodings that are not X3D fields. */
const IGNORED_ATTRIBUTE =
	/^(id|class|style|on[a-z]+|xmlns(:.*)?|xsd:.*|render|width|height|showstat|showlog|showprogress|disabledoubleclick|x3dom-.*)$/i;

/** Elements that are not nodes, and what becomes of them. */
const NOT_NODES = {
	route: 'route',
	import: 'unsupported',
	export: 'unsupported',
	protodeclare: 'unsupported',
	externprotodeclare: 'unsupported',
	protoinstance: 'unsupported',
	field: 'skip',
	fieldvalue: 'skip',
	is: 'skip',
	connect: 'skip',
	head: 'head',
	scene: 'scene',
	x3d: 'x3d',
};

/**
 * @typedef {{ fromNode: string, fromField: string, toNode: string, toField: string, source: object }} Route
 * @typedef {{ root: X3DNode, routes: Route[], defs: Map<string, X3DNode>, url: string }} X3DScene
 * @typedef {{ url: string, isPage: boolean, version: string, profile: string,
 *   meta: Record<string, string>, components: { name: string, level: number }[],
 *   units: { category: string, name: string, conversionFactor: number }[], scenes: X3DScene[],
 *   diagnostics: Diagnostics }} X3DDocument
 */

/**
 * Parses X3D text into node trees, one per scene (a page may hold several <x3d> elements).
 *
 * @param {string} text
 * @param {{ url?: string, registry?: NodeRegistry, diagnostics?: Diagnostics, allScenes?: boolean, strict?: boolean, maxDepth?: number, maxElements?: number }} [options]
 *   maxDepth: elements nested deeper are left out with an error diagnostic (default 256)
 *   maxElements: elements after this many are left out with a warning (default 100,000)
 * @returns {X3DDocument}
 */
export function parseX3D(text, options = {}) {
	const url = options.url ?? '';
	const registry = options.registry ?? new NodeRegistry();
	const diagnostics = options.diagnostics ?? new Diagnostics({ strict: options.strict });
	if (/^\s*#(VRML|X3D) V/.test(text.slice(0, 64))) {
		throw new X3DLoadError({
			severity: 'error',
			url,
			message:
				"this is the ClassicVRML encoding (.x3dv/.wrl), not XML: it is not supported (three.js's VRMLLoader reads VRML97)",
		});
	}
	const source = new SourceText(text, {
		url,
		allScenes: options.allScenes,
		maxDepth: options.maxDepth,
		maxElements: options.maxElements,
	});
	if (source.isPage && source.regions.length === 0) {
		throw new X3DLoadError({ severity: 'error', url, message: 'the page holds no <x3d> element' });
	}
	for (const repair of source.repairs) {
		diagnostics.warn(null, `HTML markup repaired: ${repair.message}`, {
			url,
			...source.position(repair.offset),
		});
	}
	if (source.tooDeep.count > 0) {
		const { count, offset } = source.tooDeep;
		diagnostics.error(
			null,
			`${count === 1 ? 'an element' : `${count} elements`} nested deeper than ${source.maxDepth} levels (maxDepth) left out, with everything inside`,
			{ url, ...source.position(offset) },
		);
	}
	if (source.tooMany.count > 0) {
		const { count, offset } = source.tooMany;
		diagnostics.warn(
			null,
			`more than ${source.maxElements} elements (maxElements): ${count === 1 ? 'the last one' : `the last ${count}`} left out, with what they hold`,
			{ url, ...source.position(offset) },
		);
	}
	checkWellFormed(source, diagnostics);
	let parsed;
	try {
		parsed = new XMLParser(PARSER_OPTIONS).parse(source.compact);
	} catch (error) {
		// What even a forgiving read of a page cannot get past (the parser gives no position).
		throw new X3DLoadError({
			severity: 'error',
			url,
			message: `unreadable markup: ${error.message}`,
		});
	}
	const reader = new TreeReader(source, registry, diagnostics);
	const document = {
		url,
		isPage: source.isPage,
		version: '',
		profile: '',
		meta: {},
		components: [],
		units: [],
		scenes: [],
		diagnostics,
	};
	reader.readTop(parsed, document);
	if (document.scenes.length === 0) {
		throw new X3DLoadError({ severity: 'error', url, message: 'no <Scene> found' });
	}
	return document;
}

/** @type {import('fast-xml-parser').X2jOptions} */
const PARSER_OPTIONS = {
	preserveOrder: true,
	ignoreAttributes: false,
	attributeNamePrefix: '',
	parseAttributeValue: false,
	parseTagValue: false,
	trimValues: true,
	processEntities: true,
	htmlEntities: true,
	allowBooleanAttributes: true,
	ignoreDeclaration: true,
	ignorePiTags: true,
	cdataPropName: '#cdata',
	commentPropName: false,
	maxNestedTags: 10000, // never reached: SourceText leaves out what is deeper than maxDepth
};

/** Malformed XML is an error with line and column; a page's HTML is forgiven with a warning. */
function checkWellFormed(source, diagnostics) {
	const result = XMLValidator.validate(source.compact, { allowBooleanAttributes: true });
	if (result === true) return;
	const { line, column } = source.originalPosition(result.err.line, result.err.col);
	// The validator's message may cite another position of the text it saw: map that one back too.
	const detail = result.err.msg.replace(/line (\d+), col (\d+)/g, (_, l, c) => {
		const original = source.originalPosition(Number(l), Number(c));
		return `line ${original.line}, column ${original.column}`;
	});
	const message = `malformed XML: ${detail}`;
	if (!source.isPage)
		throw new X3DLoadError({ severity: 'error', message, url: source.url, line, column });
	diagnostics.warn(null, `${message} (HTML page: read as far as possible)`, {
		url: source.url,
		line,
		column,
	});
}

class TreeReader {
	constructor(source, registry, diagnostics) {
		this.source = source;
		this.registry = registry;
		this.diagnostics = diagnostics;
		this.scene = null;
		/** DEF names of nodes whose element is still open: a USE of one is a cycle. */
		this.open = new Set();
	}

	readTop(items, document) {
		for (const item of items) {
			const name = elementName(item);
			if (!name) continue;
			const kind = NOT_NODES[name.toLowerCase()];
			if (kind === 'x3d') this.readX3D(item, name, document);
			else if (kind === 'scene') document.scenes.push(this.readScene(item, name));
		}
	}

	readX3D(item, name, document) {
		const attributes = item[ATTRIBUTES] ?? {};
		for (const [key, value] of Object.entries(attributes)) {
			const lower = key.toLowerCase();
			if (lower === 'version') document.version = value;
			else if (lower === 'profile') document.profile = value;
		}
		for (const child of item[name]) {
			const childName = elementName(child);
			if (!childName) continue;
			const kind = NOT_NODES[childName.toLowerCase()];
			if (kind === 'head') this.readHead(child, childName, document);
			else if (kind === 'scene') document.scenes.push(this.readScene(child, childName));
		}
	}

	readHead(item, name, document) {
		for (const child of item[name]) {
			const childName = elementName(child);
			if (!childName) continue;
			const attributes = lowerKeys(child[ATTRIBUTES]);
			const lower = childName.toLowerCase();
			if (lower === 'meta' && attributes.name !== undefined) {
				document.meta[attributes.name] = attributes.content ?? '';
			} else if (lower === 'component') {
				document.components.push({
					name: attributes.name ?? '',
					level: Number(attributes.level ?? 1),
				});
			} else if (lower === 'unit') {
				const unit = {
					category: attributes.category ?? '',
					name: attributes.name ?? '',
					conversionFactor: Number(attributes.conversionfactor ?? 1),
				};
				document.units.push(unit);
				if (unit.conversionFactor !== 1) {
					this.diagnostics.warn(
						null,
						`UNIT ${unit.category} "${unit.name}" (factor ${unit.conversionFactor}) is not applied: values are read as written`,
						this.where(child),
					);
				}
			}
		}
	}

	readScene(item, name) {
		const root = new X3DNode(this.registry.get('Group') ?? null, 'Scene');
		root.type = 'Scene';
		root.source = this.where(item);
		this.scene = { root, routes: [], defs: new Map(), url: this.source.url };
		this.readChildren(item[name], root);
		return this.scene;
	}

	readChildren(items, parent) {
		for (const item of items) {
			const name = elementName(item);
			if (!name) continue;
			this.readElement(item, name, parent);
		}
	}

	readElement(item, name, parent) {
		const kind = NOT_NODES[name.toLowerCase()];
		if (kind === 'route') return this.readRoute(item);
		if (kind === 'skip') return;
		if (kind === 'unsupported' || kind === 'head' || kind === 'x3d' || kind === 'scene') {
			this.diagnostics.warn(
				parent,
				`<${name}> is not supported here and is ignored`,
				this.where(item),
			);
			return;
		}
		const attributes = item[ATTRIBUTES] ?? {};
		const use = attributeCaseless(attributes, 'USE');
		const node =
			use !== undefined
				? this.resolveUse(use, item, name, parent)
				: this.createNode(item, name, attributes, parent);
		if (!node) return;
		this.place(node, parent, attributeCaseless(attributes, 'containerField'), item);
	}

	createNode(item, name, attributes, parent) {
		const type = this.registry.get(name) ?? null;
		const node = new X3DNode(type, name);
		node.source = this.where(item);
		node.parent = parent;
		const def = attributeCaseless(attributes, 'DEF');
		if (def !== undefined && def !== '') {
			node.def = def;
			if (this.scene.defs.has(def)) {
				this.diagnostics.warn(node, `DEF "${def}" is defined again; later USEs refer to this one`);
			}
			this.scene.defs.set(def, node);
			this.open.add(def);
		}
		const explicitContainer = attributeCaseless(attributes, 'containerField');
		if (explicitContainer) node.containerField = explicitContainer;
		const aliased = [];
		for (const [key, raw] of Object.entries(attributes)) this.setAttribute(node, key, raw, aliased);
		if (aliased.length) this.resolveAliases(node, aliased);
		this.readChildren(item[name], node);
		if (def) this.open.delete(def);
		return node;
	}

	/** Sets the field an attribute names; an alias of another type goes to `aliased`, resolved after all the attributes. */
	setAttribute(node, key, attribute, aliased) {
		// The parser gives `true` for an attribute without a value (broken markup).
		const raw = typeof attribute === 'string' ? attribute : '';
		const lower = key.toLowerCase();
		if (
			lower === SOURCE_ATTRIBUTE ||
			lower === 'def' ||
			lower === 'use' ||
			lower === 'containerfield'
		)
			return;
		if (!node.nodeType) {
			node.attributes[key] = this.valueText(raw);
			return;
		}
		const field = node.nodeType.field(key);
		if (!field) {
			const alias = node.nodeType.alias(key);
			if (alias) aliased.push({ alias, raw });
			else if (!IGNORED_ATTRIBUTE.test(key))
				this.diagnostics.warn(node, `unknown field "${key}" ignored`);
			return;
		}
		if (isNodeType(field.type)) {
			this.diagnostics.warn(node, `a node field cannot be set from an attribute; ignored`, {
				field: field.name,
			});
			return;
		}
		const report = (message) => this.diagnostics.warn(node, message, { field: field.name });
		node.fields[field.name] = this.checkRange(
			field,
			this.parseValue(field.type, raw, report, field.value),
			report,
		);
	}

	/** An attribute's text (in place, or lifted out as a span) parsed as a value of `type`. */
	parseValue(type, raw, report, fallback) {
		if (!raw.startsWith(SPAN_PREFIX)) return parseFieldValue(type, raw, report, fallback);
		const index = Number(raw.slice(SPAN_PREFIX.length));
		const [start, end, hasEntity] = this.source.spans[index];
		// (SourceText lifts every value holding U+0001, so the index is always its own.)
		return hasEntity
			? parseFieldValue(type, this.source.spanText(index), report, fallback)
			: parseFieldValue(type, this.source.text, report, fallback, start, end);
	}

	/** The value, or the field's default (after a warning) when it lies outside the declared range. */
	checkRange(field, value, report) {
		if (!field.range || inRange(field.range, value)) return value;
		report(
			`${describe(value)} is outside ${field.range.text}; the default ${describe(field.value)} is used`,
		);
		return field.value;
	}

	/**
	 * Aliases of another type (the draft's pointSizeAttenuation), once the node's own
	 * attributes are set: the declared field wins when the file sets both (a warning if
	 * they differ); otherwise the alias's value, converted, becomes the field's. A
	 * malformed alias value is reported and ignored.
	 */
	resolveAliases(node, aliased) {
		for (const { alias, raw } of aliased) {
			const { field } = alias;
			const report = (message) => this.diagnostics.warn(node, message, { field: alias.name });
			let invalid = '';
			const value = this.parseValue(
				alias.type,
				raw,
				(message, problem) => (problem ? (invalid ||= problem) : report(message)),
				undefined,
			);
			const current = `${field.name} ${describe(node.fields[field.name])}`;
			if (invalid) {
				report(`${invalid}; ignored (${current} is used)`);
				continue;
			}
			const converted = alias.convert(value, field.value, report);
			if (node.has(field.name)) {
				if (!sameNumbers(converted, node.fields[field.name]))
					report(`'${clip(this.valueText(raw).trim())}' differs from ${current}, which is used`);
				continue;
			}
			node.fields[field.name] = this.checkRange(field, converted, report);
		}
	}

	valueText(raw) {
		return raw.startsWith(SPAN_PREFIX)
			? this.source.spanText(Number(raw.slice(SPAN_PREFIX.length)))
			: raw;
	}

	resolveUse(use, item, name, parent) {
		const where = this.where(item);
		const target = this.scene.defs.get(use);
		if (!target) {
			this.diagnostics.error(
				parent,
				`USE "${use}" before its DEF (or no DEF "${use}"); <${name}> left out`,
				where,
			);
			return null;
		}
		if (this.open.has(use)) {
			this.diagnostics.error(
				parent,
				`USE "${use}" inside its own DEF makes a cycle; left out`,
				where,
			);
			return null;
		}
		if (target.type.toLowerCase() !== name.toLowerCase()) {
			this.diagnostics.warn(parent, `<${name} USE="${use}"> refers to a ${target.type}`, where);
		}
		return target;
	}

	/** Puts `node` in the parent's field named by containerField (the element's, or the type's default). */
	place(node, parent, explicitContainer, item) {
		const fieldName =
			explicitContainer ||
			defaultContainer(node, parent) ||
			node.nodeType?.containerField ||
			'children';
		const parentType = parent.nodeType;
		const field = parentType ? parentType.field(fieldName) : undefined;
		const where = this.where(item);
		if (parent.type === 'Scene' && node.nodeType && node.nodeType.containerField !== 'children') {
			// The scene root holds children nodes only (a Coordinate or a Material cannot stand there).
			this.diagnostics.warn(node, `${node.type} cannot stand at the scene root; ignored`, where);
			return;
		}
		if (!parentType || parent.type === 'Scene') {
			// Unknown parents and the scene root keep whatever they hold as children.
			pushNode(parent, 'children', node);
			return;
		}
		if (!field || !isNodeType(field.type)) {
			const fallback =
				explicitContainer && node.nodeType
					? parentType.field(node.nodeType.containerField)
					: undefined;
			if (fallback && isNodeType(fallback.type)) {
				this.diagnostics.warn(
					node,
					`${parent.type} has no field "${fieldName}"; placed in "${fallback.name}"`,
					where,
				);
				return this.putInField(parent, fallback, node, where);
			}
			const what = node.nodeType
				? `${parent.type} has no node field "${fieldName}"`
				: `unknown node ${node.type} (not registered with this loader) in ${parent.type}`;
			this.diagnostics.warn(node, `${what}; ignored`, where);
			return;
		}
		this.putInField(parent, field, node, where);
	}

	putInField(parent, field, node, where) {
		if (field.type === 'MFNode') {
			pushNode(parent, field.name, node);
		} else if (parent.has(field.name) && parent.fields[field.name] !== null) {
			this.diagnostics.warn(
				node,
				`${parent.type}.${field.name} holds one node and already has a ${parent.fields[field.name].type}; ignored`,
				where,
			);
		} else {
			parent.fields[field.name] = node;
		}
	}

	readRoute(item) {
		const a = lowerKeys(item[ATTRIBUTES]);
		const route = {
			fromNode: a.fromnode ?? '',
			fromField: a.fromfield ?? '',
			toNode: a.tonode ?? '',
			toField: a.tofield ?? '',
			source: this.where(item),
		};
		if (!route.fromNode || !route.fromField || !route.toNode || !route.toField) {
			this.diagnostics.warn(
				null,
				`ROUTE needs fromNode, fromField, toNode and toField; ignored`,
				route.source,
			);
			return;
		}
		this.scene.routes.push(route);
	}

	where(item) {
		const index = item[ATTRIBUTES]?.[SOURCE_ATTRIBUTE];
		const position = index === undefined ? undefined : this.source.tagPosition(Number(index));
		return { url: this.source.url, line: position?.line, column: position?.column };
	}
}

/** A short rendering of a field value for messages. */
function describe(value) {
	if (typeof value === 'object' && value !== null && 'length' in value)
		return value.length <= 8 ? Array.from(value).join(' ') : `${value.length} values`;
	return String(value);
}

const clip = (text) => (text.length > 40 ? `${text.slice(0, 40)}…` : text);

/** Whether two values hold the same numbers at single precision (an MFFloat alias of a double-parsed field). */
function sameNumbers(a, b) {
	if (typeof a === 'number' || typeof b === 'number') return Math.fround(a) === Math.fround(b);
	if (a?.length !== b?.length) return false;
	for (let i = 0; i < a.length; i++) if (Math.fround(a[i]) !== Math.fround(b[i])) return false;
	return true;
}

function pushNode(parent, fieldName, node) {
	if (!Object.hasOwn(parent.fields, fieldName)) parent.fields[fieldName] = [];
	parent.fields[fieldName].push(node);
}

function elementName(item) {
	for (const key in item) if (key !== ATTRIBUTES && key[0] !== '#') return key;
	return '';
}

function attributeCaseless(attributes, name) {
	if (name in attributes) return attributes[name];
	const lower = name.toLowerCase();
	for (const key in attributes) if (key.toLowerCase() === lower) return attributes[key];
	return undefined;
}

function lowerKeys(attributes = {}) {
	const out = {};
	for (const [key, value] of Object.entries(attributes)) out[key.toLowerCase()] = value;
	return out;
}

/**
 * X3D 4's default for metadata nodes inside a MetadataSet: they are its `value`s
 * (elsewhere a metadata node is its parent's `metadata`). Files that wrote
 * containerField='value' or 'metadata' keep what they wrote.
 */
function defaultContainer(node, parent) {
	return parent.type === 'MetadataSet' && /^Metadata/.test(node.type) ? 'value' : '';
}
