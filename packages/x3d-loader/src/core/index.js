// The three.js-free core: X3D text to a tree of typed X3D nodes. Runs in Node and browsers.
import { allNodeTypes } from './nodes/index.js';
import { parseX3D as parseWithRegistry } from './parse.js';
import { NodeRegistry } from './registry.js';

let everyNodeType;

/**
 * X3D text to typed node trees. Without `options.registry`, fields are typed by
 * every node type the package declares (the loader passes its own registry).
 * @param {string} text
 * @param {Parameters<typeof parseWithRegistry>[1]} [options]
 */
export function parseX3D(text, options = {}) {
	everyNodeType ??= new NodeRegistry(allNodeTypes);
	return parseWithRegistry(text, { registry: everyNodeType, ...options });
}
export { NodeRegistry } from './registry.js';
export { NodeType, X3DNode, defineNode } from './node.js';
export { parseFieldValue, parseMFString, componentsOf, isNodeType, FIELD_TYPES } from './fields.js';
export { scanNumbers } from './numbers.js';
export { Diagnostics, X3DLoadError, formatDiagnostic } from './diagnostics.js';
export { SourceText, decodeEntities } from './source.js';
export * from './nodes/index.js';
