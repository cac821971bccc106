#!/usr/bin/env node
// Converts a binary little-endian PLY point cloud (x y z, optional red green
// blue) into X3DOM BinaryGeometry: Int16 coordinates and Uint8 colours in .bin
// files, and an .x3d scene that references them.
//
//   node tools/ply-to-binarygeometry.js cloud.ply out/ [--name cloud] [--title "…"] [--padded]
//
// --padded writes 4 values per point, as X3DOM's own data (`coord.bin+8`,
// `color.bin+4`): 12 bytes instead of 9, but 4-component positions upload as
// they are where ANGLE (D3D11, Vulkan) would convert 3-component 16-bit ones.
//
// Quantisation as X3DOM decodes it (docs/design.md §2): pos = position + size · v / 32767,
// with position the box centre and size its extent (X3DOM's bounding volume is
// position ± size/2), so v = round((p − position) / size · 32767) lies in
// ±16384 and the step is size / 32767 per axis. Computed in float64.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, extname, join } from 'node:path';
import { parseArgs } from 'node:util';

const PLY_TYPES = {
	char: ['getInt8', 1],
	int8: ['getInt8', 1],
	uchar: ['getUint8', 1],
	uint8: ['getUint8', 1],
	short: ['getInt16', 2],
	int16: ['getInt16', 2],
	ushort: ['getUint16', 2],
	uint16: ['getUint16', 2],
	int: ['getInt32', 4],
	int32: ['getInt32', 4],
	uint: ['getUint32', 4],
	uint32: ['getUint32', 4],
	float: ['getFloat32', 4],
	float32: ['getFloat32', 4],
	double: ['getFloat64', 8],
	float64: ['getFloat64', 8],
};

/** The vertices of a binary little-endian PLY: x y z as float64, colours as 0–255. */
export function readPLY(bytes) {
	const headerEnd = bytes.indexOf('end_header\n');
	if (headerEnd < 0) throw new Error('not a PLY file: no end_header');
	const header = bytes.subarray(0, headerEnd).toString('latin1').split('\n');
	if (header[0].trim() !== 'ply') throw new Error('not a PLY file');
	const format = header.find((l) => l.startsWith('format '));
	if (!format?.includes('binary_little_endian'))
		throw new Error(`only binary_little_endian PLY is read, this is '${format}'`);
	let count = 0;
	let inVertex = false;
	const properties = [];
	let recordSize = 0;
	for (const line of header) {
		const words = line.trim().split(/\s+/);
		if (words[0] === 'element') {
			if (inVertex) break; // only the vertex element, which comes first here
			inVertex = words[1] === 'vertex';
			if (inVertex) count = Number(words[2]);
			else if (count === 0) throw new Error(`the first element is '${words[1]}', not vertex`);
		} else if (words[0] === 'property' && inVertex) {
			if (words[1] === 'list')
				throw new Error('list properties in the vertex element are not read');
			const type = PLY_TYPES[words[1]];
			if (!type) throw new Error(`unknown PLY type '${words[1]}'`);
			properties.push({ name: words[2], getter: type[0], offset: recordSize });
			recordSize += type[1];
		}
	}
	const byName = Object.fromEntries(properties.map((p) => [p.name, p]));
	for (const name of ['x', 'y', 'z'])
		if (!byName[name]) throw new Error(`no vertex property ${name}`);
	const hasColor = ['red', 'green', 'blue'].every((name) => byName[name]);
	const view = new DataView(bytes.buffer, bytes.byteOffset + headerEnd + 'end_header\n'.length);
	if (view.byteLength < count * recordSize)
		throw new Error(
			`${count} vertices of ${recordSize} bytes need ${count * recordSize} bytes, the file has ${view.byteLength}`,
		);
	const positions = new Float64Array(count * 3);
	const colors = hasColor ? new Uint8Array(count * 3) : null;
	const read = (p, at) => view[p.getter](at + p.offset, true);
	// 16-bit colours (as LAS writes them) are scaled to bytes.
	const colorShift = hasColor && byName.red.getter === 'getUint16' ? 8 : 0;
	for (let i = 0; i < count; i++) {
		const at = i * recordSize;
		positions[i * 3] = read(byName.x, at);
		positions[i * 3 + 1] = read(byName.y, at);
		positions[i * 3 + 2] = read(byName.z, at);
		if (colors)
			['red', 'green', 'blue'].forEach((name, k) => {
				colors[i * 3 + k] = read(byName[name], at) >> colorShift;
			});
	}
	return { count, positions, colors };
}

/** Int16 quantisation around the box centre; see the file's head. */
export function quantize(positions) {
	const min = [Infinity, Infinity, Infinity];
	const max = [-Infinity, -Infinity, -Infinity];
	for (let i = 0; i < positions.length; i += 3)
		for (let k = 0; k < 3; k++) {
			if (positions[i + k] < min[k]) min[k] = positions[i + k];
			if (positions[i + k] > max[k]) max[k] = positions[i + k];
		}
	const position = min.map((m, k) => (m + max[k]) / 2);
	const size = min.map((m, k) => max[k] - m);
	const coords = new Int16Array(positions.length);
	for (let i = 0; i < positions.length; i += 3)
		for (let k = 0; k < 3; k++)
			coords[i + k] =
				size[k] > 0 ? Math.round(((positions[i + k] - position[k]) / size[k]) * 32767) : 0;
	return { coords, position, size, min, max };
}

/** Records of `values` numbers per point, the extra ones `fill`. */
function padded(array, values, fill) {
	const out = new array.constructor((array.length / 3) * values).fill(fill);
	for (let i = 0, j = 0; i < array.length; i += 3, j += values)
		out.set(array.subarray(i, i + 3), j);
	return out;
}

function scene({ name, title, count, position, size, coordFile, colorFile }) {
	const distance = Math.max(...size) * 1.2;
	const viewpoint = [position[0], position[1], position[2] + distance];
	return `<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd">
<X3D profile='Immersive' version='3.3'>
  <head>
    <meta name='title' content='${title}'/>
    <meta name='generator' content='tools/ply-to-binarygeometry.js'/>
  </head>
  <Scene>
    <NavigationInfo type='"EXAMINE" "ANY"'/>
    <Viewpoint description='Top' position='${viewpoint.join(' ')}' centerOfRotation='${position.join(' ')}'/>
    <Shape>
      <Appearance>
        <Material emissiveColor='1 1 1'/>
      </Appearance>
      <BinaryGeometry DEF='${name}' vertexCount='${count}' primType='"POINTS"'
        position='${position.join(' ')}' size='${size.join(' ')}'
        coord='${coordFile}' coordType='Int16'${colorFile ? `\n        color='${colorFile}' colorType='Uint8'` : ''}/>
    </Shape>
  </Scene>
</X3D>
`;
}

function main() {
	const { values, positionals } = parseArgs({
		allowPositionals: true,
		options: { name: { type: 'string' }, title: { type: 'string' }, padded: { type: 'boolean' } },
	});
	const [input, outDir] = positionals;
	if (!input || !outDir) {
		console.error(
			'usage: node tools/ply-to-binarygeometry.js cloud.ply outDir [--name cloud] [--title "…"] [--padded]',
		);
		process.exit(2);
	}
	const name = values.name ?? basename(input, extname(input));
	const { count, positions, colors } = readPLY(readFileSync(input));
	const { coords, position, size, min, max } = quantize(positions);
	mkdirSync(outDir, { recursive: true });
	const coordFile = `${name}_coord.bin${values.padded ? '+8' : ''}`;
	const colorFile = colors ? `${name}_color.bin${values.padded ? '+4' : ''}` : null;
	const coordData = values.padded ? padded(coords, 4, 0) : coords;
	writeFileSync(join(outDir, coordFile), new Uint8Array(coordData.buffer));
	if (colors)
		writeFileSync(join(outDir, colorFile), values.padded ? padded(colors, 4, 255) : colors);
	writeFileSync(
		join(outDir, `${name}.x3d`),
		scene({ name, title: values.title ?? name, count, position, size, coordFile, colorFile }),
	);
	console.log(
		`${count} points → ${join(outDir, name)}.x3d, ${coordFile}${colorFile ? `, ${colorFile}` : ''}`,
	);
	console.log(`box min ${min.join(' ')}\n    max ${max.join(' ')}`);
	console.log(`step ${size.map((s) => s / 32767).join(' ')}`);
}

if (import.meta.url === `file://${process.argv[1]}`) main();
