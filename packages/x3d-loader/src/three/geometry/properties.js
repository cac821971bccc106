// Checks shared by the geometry handlers on their property nodes and fields.
import { readColors, readNormals, readTexCoords } from './attributes.js';

const UNSUPPORTED = ['attrib', 'fogCoord'];

/**
 * A property read by attributes.js, or null after a warning when it holds no values
 * (an empty Color would leave every polygon out for its indices).
 * @template {{ count: number } | null} T
 * @param {T} property
 */
export function propertyCount(property, node, context, field, what) {
	if (!property || property.count > 0) return property;
	context.warn(node, `the ${field} node has no ${what}; left out`, { field });
	return null;
}

/** attrib and fogCoord are not drawn: one warning each when set. */
export function warnUnsupportedFields(node, context) {
	for (const field of UNSUPPORTED) {
		if (!node.nodeType.fields.has(field)) continue;
		const value = node.fields[field];
		if (Array.isArray(value) ? value.length > 0 : Boolean(value))
			context.warn(node, `${field} is not supported; ignored`, { field });
	}
}

/**
 * The Normal, Color and TextureCoordinate of a face geometry whose corners index
 * them directly, each left out with a warning when it is empty or has fewer
 * values than it needs.
 * @param {(perVertex: boolean) => { count: number, of: string }} needed  how many values, for what
 */
export function readFaceProperties(node, context, needed) {
	const f = node.fields;
	const check = (property, field, what, perVertex) => {
		const read = propertyCount(property, node, context, field, what);
		if (!read) return null;
		const { count, of } = needed(perVertex);
		if (read.count >= count) return read;
		context.warn(node, `${read.count} ${what} for ${count} ${of}; ${what} left out`, { field });
		return null;
	};
	return {
		normals: check(readNormals(node, context), 'normal', 'normals', f.normalPerVertex),
		colors: check(readColors(node, context), 'color', 'colours', f.colorPerVertex),
		texCoords: check(readTexCoords(node, context), 'texCoord', 'texture coordinates', true),
	};
}
