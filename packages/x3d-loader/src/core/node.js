// X3D node types (their declared fields) and node instances.
import { FIELD_TYPES, isNodeType, parseRange } from './fields.js';

const EMPTY = {
	MFNode: Object.freeze([]),
	MFString: Object.freeze([]),
	MFBool: Object.freeze([]),
};
const EMPTY_TYPED = {
	MFInt32: Int32Array,
	MFDouble: Float64Array,
	MFTime: Float64Array,
	MFVec2d: Float64Array,
	MFVec3d: Float64Array,
	MFVec4d: Float64Array,
};

function freezeDefault(type, value) {
	if (!type.startsWith('MF') || EMPTY[type]) {
		if (value === undefined && EMPTY[type]) return EMPTY[type];
		return Array.isArray(value) ? Object.freeze(value.slice()) : value;
	}
	// Numeric MF defaults are typed arrays like parsed values. They are shared by
	// every node that does not set the field: builders must not write into them.
	const ArrayType = EMPTY_TYPED[type] ?? Float32Array;
	return ArrayType.from(value ?? []);
}

/**
 * A node type: its name, X3D component, default containerField and declared
 * fields (type and default). Field names match case-insensitively, because
 * X3DOM pages write `diffusecolor`.
 */
export class NodeType {
	/**
	 * @param {string} name
	 * @param {{ component: string, containerField?: string, fields?: Record<string, [string, unknown?, string?]>, aliases?: Record<string, string | import('../../types/core.js').FieldAliasSpec>, abstract?: boolean }} spec
	 *   fields: name → [type, default, range]; the range is written as X3D's tables write
	 *   it (`[0,1]`, `(0,∞)`) and checked where the field is parsed (a value outside is
	 *   reported and the default used). aliases map legacy or X3DOM field names to declared
	 *   ones: a name (same type), or `{ field, type, convert }` for a name of another type,
	 *   resolved once where the attributes are parsed (`resolveAliases` in parse.js).
	 */
	constructor(name, { component, containerField = 'children', fields = {}, aliases = {} }) {
		this.name = name;
		this.component = component;
		this.containerField = containerField;
		/** @type {Map<string, import('../../types/core.js').FieldDeclaration>} */
		this.fields = new Map();
		this.byLowerName = new Map();
		/** Aliases of another type, by lower-case name (see `alias`). */
		this.typedAliases = new Map();
		// Defaults, the prototype of every instance's `fields`. Not frozen: a frozen
		// prototype would make assigning an own field of the same name throw.
		this.defaults = Object.create(null);
		const all = { metadata: ['SFNode', null], ...fields };
		for (const [fieldName, [type, value, range]] of Object.entries(all)) {
			if (!FIELD_TYPES.has(type))
				throw new Error(`NodeType ${name}: field ${fieldName} has unknown type ${type}`);
			const field = /** @type {import('../../types/core.js').FieldDeclaration} */ (
				Object.freeze({
					name: fieldName,
					type,
					value: freezeDefault(type, value),
					range: parseRange(range),
				})
			);
			this.fields.set(fieldName, field);
			this.byLowerName.set(fieldName.toLowerCase(), field);
			this.defaults[fieldName] = field.value;
		}
		for (const [alias, target] of Object.entries(aliases)) {
			const targetName = typeof target === 'string' ? target : target.field;
			const field = this.fields.get(targetName);
			if (!field) throw new Error(`NodeType ${name}: alias ${alias} names no field ${targetName}`);
			if (typeof target === 'string') this.byLowerName.set(alias.toLowerCase(), field);
			else {
				if (!FIELD_TYPES.has(target.type))
					throw new Error(`NodeType ${name}: alias ${alias} has unknown type ${target.type}`);
				this.typedAliases.set(
					alias.toLowerCase(),
					Object.freeze({ name: alias, type: target.type, field, convert: target.convert }),
				);
			}
		}
		Object.freeze(this);
	}

	/** The declared field for an attribute name, matched case-insensitively (and by alias). */
	field(name) {
		return this.fields.get(name) ?? this.byLowerName.get(name.toLowerCase());
	}

	/** An alias of another type (the draft's MFFloat `pointSizeAttenuation` for `attenuation`), or undefined. */
	alias(name) {
		return this.typedAliases.size ? this.typedAliases.get(name.toLowerCase()) : undefined;
	}
}

/** Shorthand for a node module: `export default defineNode('Box', { … })`. */
export const defineNode = (name, spec) => new NodeType(name, spec);

/**
 * One node of a parsed scene. `fields` holds every declared field: the values
 * the file set are own properties, the rest come from the type's defaults (its
 * prototype), so `node.fields.diffuseColor` always has a value and
 * `node.has('diffuseColor')` tells whether the file set it.
 */
export class X3DNode {
	/**
	 * @param {NodeType | null} type  null for a node type the registry does not know
	 * @param {string} typeName  the name as the file wrote it, for unknown types
	 */
	constructor(type, typeName) {
		this.nodeType = type;
		this.type = type ? type.name : typeName;
		this.fields = Object.create(type ? type.defaults : null);
		/** The DEF name, or ''. */
		this.def = '';
		/** containerField written on the element, or '' for the type's default. */
		this.containerField = '';
		/** Attributes of an unknown node type, kept as text. */
		this.attributes = type ? null : Object.create(null);
		/** Where the node was defined: { url, line, column }. */
		this.source = null;
		/** The node it was first placed in (for paths in messages). */
		this.parent = null;
	}

	get known() {
		return this.nodeType !== null;
	}

	/** Whether the file set this field (rather than leaving its default). */
	has(fieldName) {
		return Object.hasOwn(this.fields, fieldName);
	}

	/** The nodes held in a SFNode or MFNode field, as an array. */
	nodes(fieldName) {
		const value = this.fields[fieldName];
		if (value == null) return [];
		return Array.isArray(value) ? value : [value];
	}

	/** Nodes in every node field, or in `children` of an unknown node. */
	*childNodes() {
		if (!this.nodeType) {
			yield* this.nodes('children');
			return;
		}
		for (const field of this.nodeType.fields.values()) {
			if (isNodeType(field.type)) yield* this.nodes(field.name);
		}
	}

	/** e.g. `Transform "Arm"`: the type and DEF name. */
	get label() {
		return this.def ? `${this.type} "${this.def}"` : this.type;
	}

	/** The path from the scene root, e.g. `Scene/Transform "Arm"/Shape/IndexedFaceSet`. */
	get path() {
		const parts = [];
		for (let node = this; node; node = node.parent) parts.push(node.label);
		return parts.reverse().join('/');
	}
}
