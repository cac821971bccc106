// Point clouds the streaming tests write: a seeded plane of points, packed by
// x3d-pack (the one writer of docs/point-octree.md) into a folder, and what the
// tests need to know about the nodes it wrote, read from the files themselves
// (a node's point count is its n/<node>.pos.bin's size / 6: Int16 x y z).
import { readdir, readFile, stat } from 'node:fs/promises';
import { basename, join } from 'node:path';
import { pack } from '@pointprops/x3d-pack';

/** A small seedable PRNG (mulberry32). */
export function seeded(seed) {
	let state = seed >>> 0;
	return () => {
		state = (state + 0x6d2b79f5) >>> 0;
		let t = state;
		t = Math.imul(t ^ (t >>> 15), t | 1);
		t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
		return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
	};
}

/**
 * `count` points spread uniformly over a square of `size` in the z = 0 plane
 * around `center`, colours from their place (red along x, green along y).
 */
export function planeCloud(
	count,
	{ size = 100, center = [0, 0, 0], seed = 1, thickness = 0 } = {},
) {
	const random = seeded(seed);
	const positions = new Float64Array(count * 3);
	const colors = new Uint8Array(count * 3);
	for (let i = 0; i < count; i++) {
		const u = random();
		const v = random();
		positions[i * 3] = center[0] + (u - 0.5) * size;
		positions[i * 3 + 1] = center[1] + (v - 0.5) * size;
		positions[i * 3 + 2] = center[2] + (random() - 0.5) * thickness;
		colors[i * 3] = Math.round(40 + 200 * u);
		colors[i * 3 + 1] = Math.round(40 + 200 * v);
		colors[i * 3 + 2] = 128;
	}
	return { positions, colors };
}

/**
 * Packs `cloud` with x3d-pack into `output` (one worker: the tests run side by
 * side) and lists the nodes it wrote.
 * @param {{ positions: Float64Array, colors?: Uint8Array }} cloud
 * @param {string} output  a new or empty folder
 * @param {import('@pointprops/x3d-pack').PackOptions | object} [options]  x3d-pack's, without output
 * @returns {Promise<import('@pointprops/x3d-pack').PackResult & { root: string, text: string,
 *   nodes: Map<string, { name: string, depth: number, count: number }> }>}
 */
export async function packCloud(cloud, output, options = {}) {
	const result = await pack(cloud, { name: 'cloud', workers: 1, ...options, output });
	return {
		...result,
		root: basename(result.scene),
		text: await readFile(result.scene, 'utf8'),
		nodes: await writtenNodes(output),
	};
}

/** packCloud of a plane cloud. */
export function packPlane(output, count, cloudOptions = {}, packOptions = {}) {
	return packCloud(planeCloud(count, cloudOptions), output, packOptions);
}

/** The nodes of an x3d-pack output, by name, from its n/<node>.pos.bin files. */
export async function writtenNodes(output) {
	const nodes = new Map();
	for (const file of (await readdir(join(output, 'n'))).sort()) {
		const match = /^(r[0-7]*)\.pos\.bin$/.exec(file);
		if (!match) continue;
		const { size } = await stat(join(output, 'n', file));
		nodes.set(match[1], { name: match[1], depth: match[1].length - 1, count: size / 6 });
	}
	return nodes;
}
