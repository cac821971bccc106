// Browser half of the text-path bench: the loader, and DOMParser + split as a baseline.
import { X3DLoader } from '../src/index.js';

async function fetchBytes(url) {
	const response = await fetch(url);
	return response.arrayBuffer();
}

window.bench = {
	/** Bytes already in memory → three.js scene. */
	async ours(url) {
		const bytes = await fetchBytes(url);
		const start = performance.now();
		const result = await new X3DLoader().parse(bytes, '', url);
		const ms = performance.now() - start;
		return { ms, bytes: bytes.byteLength, points: result.stats.points };
	},
	/** The same file through DOMParser, getAttribute and split/map(Number) into typed arrays. */
	async domParserSplit(url) {
		const bytes = await fetchBytes(url);
		const start = performance.now();
		const text = new TextDecoder().decode(bytes);
		const xml = new DOMParser().parseFromString(text, 'application/xml');
		const read = (selector, attribute) =>
			Float32Array.from(
				xml
					.querySelector(selector)
					.getAttribute(attribute)
					.trim()
					.split(/[\s,]+/),
				Number,
			);
		const points = read('Coordinate', 'point');
		const colors = read('Color', 'color');
		const ms = performance.now() - start;
		return { ms, bytes: bytes.byteLength, points: points.length / 3, colors: colors.length / 3 };
	},
};
window.benchReady = true;
