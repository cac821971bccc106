// Node types by name, case-insensitive (X3DOM pages write `binaryGeometry`,
// `imagetexture`, `timeSensor`), open to extension.

export class NodeRegistry {
	constructor(types = []) {
		/** @type {Map<string, import('./node.js').NodeType>} */
		this.byLowerName = new Map();
		for (const type of types) this.add(type);
	}

	/** Adds node types; a later type replaces an earlier one of the same name. */
	add(...types) {
		for (const type of types.flat()) this.byLowerName.set(type.name.toLowerCase(), type);
		return this;
	}

	get(name) {
		return this.byLowerName.get(name.toLowerCase());
	}

	has(name) {
		return this.byLowerName.has(name.toLowerCase());
	}

	get size() {
		return this.byLowerName.size;
	}

	*[Symbol.iterator]() {
		yield* this.byLowerName.values();
	}
}
