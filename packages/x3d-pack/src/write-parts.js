// Writing several buffers to a file with one system call (writev), and what
// that call did not write, part by part.
import { writeSync, writevSync } from 'node:fs';

/**
 * Writes `parts` one after the other at the file's position.
 * @param {number} fd
 * @param {Uint8Array[]} parts
 */
export function writeParts(fd, parts) {
	let done = writevSync(fd, parts);
	for (const part of parts) {
		if (done >= part.length) {
			done -= part.length;
			continue;
		}
		for (let at = done; at < part.length;) at += writeSync(fd, part, at, part.length - at);
		done = 0;
	}
}
