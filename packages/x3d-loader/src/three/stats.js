// Counts of what a load produced: shapes, primitives, draw calls, GPU bytes.

/**
 * @param {import('three').Object3D} root
 * @returns {{ shapes: number, points: number, triangles: number, lines: number, drawCalls: number, geometries: number, textures: number, gpuBytes: number }}
 */
export function computeStats(root) {
	const stats = {
		shapes: 0,
		points: 0,
		triangles: 0,
		lines: 0,
		drawCalls: 0,
		geometries: 0,
		textures: 0,
		gpuBytes: 0,
	};
	const geometries = new Set();
	const buffers = new Set();
	const textures = new Set();
	root.traverse((/** @type {any} */ object) => {
		if (object.userData.x3d?.type === 'Shape') stats.shapes++;
		if (!(object.isMesh || object.isPoints || object.isLine)) return;
		const geometry = object.geometry;
		const count = drawCount(geometry);
		stats.drawCalls++;
		if (object.isPoints) stats.points += count;
		else if (object.isLineSegments) stats.lines += Math.floor(count / 2);
		else if (object.isLine) stats.lines += Math.max(0, count - 1);
		else stats.triangles += Math.floor(count / 3);
		if (!geometries.has(geometry)) {
			geometries.add(geometry);
			const attributes = [
				...Object.values(geometry.attributes),
				...(geometry.index ? [geometry.index] : []),
			];
			for (const attribute of attributes) {
				// Interleaved attributes share one buffer: count it once.
				buffers.add(attribute.isInterleavedBufferAttribute ? attribute.data : attribute);
			}
		}
		for (const material of [object.material].flat()) {
			for (const value of Object.values(material)) if (value?.isTexture) textures.add(value);
			for (const uniform of Object.values(material.uniforms ?? {}))
				if (uniform.value?.isTexture) textures.add(uniform.value);
		}
	});
	// A buffer whose CPU copy was released after upload remembers its size.
	for (const buffer of buffers)
		stats.gpuBytes += buffer.array?.byteLength ?? buffer.releasedByteLength ?? 0;
	for (const texture of textures) stats.gpuBytes += textureBytes(texture);
	stats.geometries = geometries.size;
	stats.textures = textures.size;
	return stats;
}

function drawCount(geometry) {
	const range = geometry.drawRange;
	const total = geometry.index ? geometry.index.count : (geometry.attributes.position?.count ?? 0);
	return Math.max(0, Math.min(total - range.start, range.count));
}

function textureBytes(texture) {
	const image = texture.image;
	if (!image) return 0;
	if (image.data) return image.data.byteLength;
	const width = image.width ?? 0;
	const height = image.height ?? 0;
	return width * height * 4 * (texture.generateMipmaps ? 4 / 3 : 1);
}
