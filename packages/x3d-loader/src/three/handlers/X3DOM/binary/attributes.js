// Extra per-point buffers of a BinaryGeometry, declared by x3d-pack in a
// MetadataSet named `x3d-pack:attributes` (docs/point-octree.md): one
// MetadataString per attribute, value "url" "type" "components". They become
// BufferAttributes of that name holding the values as they are (not
// normalized), fetched and checked like the node's own buffers.
import { binaryType, TYPE_NAMES } from './types.js';
import { parseBinaryURL } from './urls.js';

export const ATTRIBUTES_METADATA = 'x3d-pack:attributes';

/**
 * Stream layouts of the extra attributes the loader option `binaryAttributes`
 * asks for ('all', the default; 'none'; or a list of names).
 * A declaration that cannot be read is warned about and left out.
 */
export function extraAttributeStreams(node, context) {
	const set = node.fields.metadata;
	if (!set || set.type !== 'MetadataSet' || set.fields.name !== ATTRIBUTES_METADATA) return [];
	const wanted = context.options.binaryAttributes ?? 'all';
	if (wanted === 'none') return [];
	const streams = [];
	const vertices = Array.from(node.fields.vertexCount ?? []).reduce((sum, n) => sum + n, 0);
	for (const item of set.nodes('value')) {
		const name = item.fields.name;
		if (Array.isArray(wanted) && !wanted.includes(name)) continue;
		const warn = (message) =>
			context.warn(
				node,
				`${ATTRIBUTES_METADATA} '${name}': ${message}; the attribute is left out`,
				{
					field: 'metadata',
				},
			);
		const [file, typeName, componentText] = item.type === 'MetadataString' ? item.fields.value : [];
		const url = parseBinaryURL(file);
		const type = binaryType(typeName);
		const components = Number(componentText);
		if (!name || !url) warn(`needs a name and a value "url" "type" "components"`);
		else if (['position', 'color', 'normal', 'uv'].includes(name))
			warn(`the name is the geometry's own`);
		else if (!type) warn(`unknown type '${typeName}' (expected one of ${TYPE_NAMES.join(', ')})`);
		else if (!(Number.isInteger(components) && components >= 1 && components <= 4))
			warn(`${componentText} components is not 1 to 4`);
		else {
			const stride = url.stride ? url.stride / type.bytes : components;
			const offset = url.offset / type.bytes;
			if (!Number.isInteger(stride) || !Number.isInteger(offset) || stride < components)
				warn(
					`offset ${url.offset} and stride ${url.stride} bytes do not fit ${components} ${type.name} values`,
				);
			else
				streams.push({
					field: `attribute:${name}`,
					attribute: name,
					url,
					type,
					used: components,
					layout: { offset, stride },
					// `file#offset+stride` of tight values: a block of a file of several (x3d-pack's attribute
					// files), one value per vertex: only those are read.
					block:
						url.interleaved && stride === components && vertices > 0 ? vertices * components : 0,
					what: `attribute '${name}' '${url.written}'`,
				});
		}
	}
	return streams;
}
