// The three.js-free core: X3D text to a tree of typed X3D nodes. Runs in Node and browsers.
export { parseX3D } from './parse.js';
export { NodeRegistry } from './registry.js';
export { NodeType, X3DNode, defineNode } from './node.js';
export { parseFieldValue, parseMFString, componentsOf, isNodeType, FIELD_TYPES } from './fields.js';
export { scanNumbers } from './numbers.js';
export { Diagnostics, X3DLoadError, formatDiagnostic } from './diagnostics.js';
export { SourceText, decodeEntities } from './source.js';
export * from './nodes/index.js';
