// The bench's cloud: Int16 positions and Uint8 colours, as X3DOM's aopt writes
// LiDAR (half the Int16 range, inside X3DOM's position ± size/2 box), made
// without Math.random for repeatability. `padded`: 4 values per point, as in
// X3DOM's own data (`coord.bin+8`, `color.bin+4`), 12 bytes instead of 9.

export function cloudBuffers(points, padded = false) {
	const values = padded ? 4 : 3;
	const coord = new Int16Array(points * values);
	const color = new Uint8Array(points * values);
	let s = 12345;
	for (let i = 0; i < coord.length; i++) {
		if (padded && i % 4 === 3) continue;
		s = (s * 1664525 + 1013904223) >>> 0;
		coord[i] = ((s >>> 16) - 32768) >> 1;
		color[i] = s >>> 24;
	}
	return { coord: coord.buffer, color: color.buffer };
}

/** File names of the buffers (the stride is part of the name, as X3DOM's data has it). */
export const fileNames = (padded) =>
	padded ? ['cloud_coord.bin+8', 'cloud_color.bin+4'] : ['cloud_coord.bin', 'cloud_color.bin'];

export function benchScene(points, padded = false) {
	const [coord, color] = fileNames(padded);
	return `<X3D><Scene><Shape><Appearance><Material/></Appearance>
<BinaryGeometry vertexCount='${points}' primType='"POINTS"' position='636590.49 849216.55 463.385' size='1177.46 562.7 114.25'
 coord='${coord}' coordType='Int16' color='${color}' colorType='Uint8'/></Shape></Scene></X3D>`;
}
