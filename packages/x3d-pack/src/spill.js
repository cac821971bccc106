// Spill files: points on disk between the passes, in blocks of columns
// (a block: count (u32), 4 zero bytes, then each column's values, padded to 8
// bytes). Writers buffer up to a byte budget and append; readers read a
// bucket's blocks straight into the target typed arrays.
import { closeSync, openSync, readSync, fstatSync, writeSync } from 'node:fs';
import { join } from 'node:path';
import { allocateColumns } from './columns.js';
import { gather } from './gather.js';

const pad8 = (n) => (n + 7) & ~7;

export class SpillWriter {
	/**
	 * @param {string} dir
	 * @param {string} tag  appended to bucket names in file names, unique per writer
	 * @param {import('./columns.js').ColumnSpec[]} specs
	 * @param {number} [budget]  bytes buffered before writing
	 */
	constructor(dir, tag, specs, budget = 32 << 20) {
		this.dir = dir;
		this.tag = tag;
		this.specs = specs;
		this.budget = budget;
		/** @type {Map<string, Buffer[]>} */
		this.pending = new Map();
		this.pendingBytes = 0;
		/** @type {Map<string, number>} points written per bucket since the last take() */
		this.counts = new Map();
		/** @type {Map<string, number>} open file descriptors, one per bucket (opening per flush costs more than writing) */
		this.fds = new Map();
	}

	fileOf(bucket) {
		return join(this.dir, `${bucket}.${this.tag}.bin`);
	}

	/** Appends the points `indices` of `columns` to `bucket`. */
	append(bucket, columns, indices) {
		const count = indices.length;
		if (count === 0) return;
		let size = 8;
		for (const s of this.specs) size += pad8(count * s.components * s.ArrayType.BYTES_PER_ELEMENT);
		const block = Buffer.allocUnsafe(size);
		block.writeUInt32LE(count, 0);
		block.writeUInt32LE(0, 4);
		let at = 8;
		for (const s of this.specs) {
			const c = s.components;
			const bytes = count * c * s.ArrayType.BYTES_PER_ELEMENT;
			const out = new s.ArrayType(block.buffer, block.byteOffset + at, count * c);
			gather(columns.arrays[s.key], out, indices, c);
			block.fill(0, at + bytes, at + pad8(bytes));
			at += pad8(bytes);
		}
		if (!this.pending.has(bucket)) this.pending.set(bucket, []);
		this.pending.get(bucket).push(block);
		this.pendingBytes += size;
		this.counts.set(bucket, (this.counts.get(bucket) ?? 0) + count);
		if (this.pendingBytes > this.budget) this.flush();
	}

	flush() {
		for (const [bucket, blocks] of this.pending) {
			let fd = this.fds.get(bucket);
			if (fd === undefined) this.fds.set(bucket, (fd = openSync(this.fileOf(bucket), 'a')));
			for (const block of blocks)
				for (let at = 0; at < block.length;) at += writeSync(fd, block, at, block.length - at);
		}
		this.pending.clear();
		this.pendingBytes = 0;
	}

	/** Writes what is pending and closes the files. */
	end() {
		try {
			this.flush();
		} finally {
			for (const fd of this.fds.values()) closeSync(fd);
			this.fds.clear();
		}
	}

	/** Points per bucket appended since the last call, with their files. */
	take() {
		const out = {};
		for (const [bucket, count] of this.counts) out[bucket] = { count, file: this.fileOf(bucket) };
		this.counts.clear();
		return out;
	}
}

/** Calls `onBlock(columns, block)` for each block of each file (numbered from 0), one block in memory at a time. */
export function forEachBlock(files, specs, onBlock) {
	let block = 0;
	for (const file of files) {
		const fd = openSync(file, 'r');
		try {
			const size = fstatSync(fd).size;
			const head = Buffer.alloc(8);
			for (let at = 0; at < size;) {
				readSync(fd, head, 0, 8, at);
				const count = head.readUInt32LE(0);
				at += 8;
				const columns = allocateColumns(specs, count);
				for (const s of specs) {
					const array = columns.arrays[s.key];
					readSync(
						fd,
						new Uint8Array(array.buffer, array.byteOffset, array.byteLength),
						0,
						array.byteLength,
						at,
					);
					at += pad8(array.byteLength);
				}
				onBlock(columns, block++);
			}
		} finally {
			closeSync(fd);
		}
	}
}

/** Reads every block of `files` (`total` points) into one set of columns. */
export function readSpill(files, specs, total) {
	const columns = allocateColumns(specs, total);
	let start = 0;
	for (const file of files) {
		const fd = openSync(file, 'r');
		try {
			const size = fstatSync(fd).size;
			const head = Buffer.alloc(8);
			for (let at = 0; at < size;) {
				readSync(fd, head, 0, 8, at);
				const count = head.readUInt32LE(0);
				at += 8;
				if (start + count > total)
					throw new Error(`x3d-pack: spill ${file} holds more than ${total} points`);
				for (const s of specs) {
					const array = columns.arrays[s.key];
					const bpe = s.ArrayType.BYTES_PER_ELEMENT;
					const bytes = count * s.components * bpe;
					readSync(
						fd,
						new Uint8Array(array.buffer, array.byteOffset + start * s.components * bpe, bytes),
						0,
						bytes,
						at,
					);
					at += pad8(bytes);
				}
				start += count;
			}
		} finally {
			closeSync(fd);
		}
	}
	if (start !== total)
		throw new Error(`x3d-pack: spill files hold ${start} points, ${total} expected`);
	return columns;
}
