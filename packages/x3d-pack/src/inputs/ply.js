export function openPLY() {
	throw new Error('todo');
}
export function decodePLYChunk() {}
