// Point clouds the streaming tests write: a seeded, level-ordered octree of a
// plane or a box of points, as docs/point-octree.md lays it out.
import { writeOctree } from './octree-writer.js';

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

/** writeOctree of a plane cloud; see octree-writer.js for the options. */
export function planeOctree(count, cloudOptions = {}, octreeOptions = {}) {
	return writeOctree(planeCloud(count, cloudOptions), octreeOptions);
}
