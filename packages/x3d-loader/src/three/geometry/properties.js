// Checks shared by the geometry handlers on their property nodes and fields.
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
