// A cheap fingerprint of a file's text, for Inline cycles by content (servers
// that answer every path with the same file): its length and FNV-1a of its
// first and last 16 Ki characters. Files that share length, head and tail are taken as one.

const PART = 16384;

/** @param {string} text */
export function contentKey(text) {
	let hash = 0x811c9dc5;
	const mix = (from, to) => {
		for (let i = from; i < to; i++) hash = Math.imul(hash ^ text.charCodeAt(i), 0x01000193);
	};
	mix(0, Math.min(text.length, PART));
	mix(Math.max(PART, text.length - PART), text.length);
	return `${text.length}:${(hash >>> 0).toString(16)}`;
}
