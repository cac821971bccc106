export function openText() {
	throw new Error('todo');
}
export function decodeTextChunk() {}
