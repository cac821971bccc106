// Opens an input by its kind (file name extension, or content for LAS):
// reads what it says about itself and how its points split into chunks.
import { openSync, readSync, closeSync } from 'node:fs';
import { extname } from 'node:path';
import { openLAS } from './las.js';
import { openPLY } from './ply.js';
import { openText } from './text.js';

/**
 * @param {string} path
 * @param {{ columns?: string[], delimiter?: string, skipLines?: number }} [options]
 */
export async function openInput(path, options = {}) {
	const extension = extname(path).toLowerCase();
	const head = Buffer.alloc(4);
	const fd = openSync(path, 'r');
	try {
		readSync(fd, head, 0, 4, 0);
	} finally {
		closeSync(fd);
	}
	const magic = head.toString('latin1');
	if (magic === 'LASF' || extension === '.las' || extension === '.laz')
		return openLAS(path, options);
	if (magic.startsWith('ply') || extension === '.ply') return openPLY(path, options);
	return openText(path, options);
}
