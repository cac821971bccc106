// Spill files: points on disk between the passes, in blocks of rows (./rows.js;
// a block: count (u32), 4 zero bytes, then count rows). Writers buffer up to a
// byte budget and append (a budget of 0: each block written as it comes);
// readers read a bucket's blocks straight into one buffer of rows.
import { closeSync, openSync, readSync, fstatSync } from 'node:fs';
import { join } from 'node:path';
import { gatherRows } from './rows.js';
import { writeParts } from './write-parts.js';

export class SpillWriter {
	/**
	 * @param {string} dir
	 * @param {string} tag  appended to bucket names in file names, unique per writer
	 * @param {number} stride  bytes per row
	 * @param {number} [budget]  bytes buffered before writing (0: appendRows writes at once)
	 */
	constructor(dir, tag, stride, budget = 32 << 20) {
		this.dir = dir;
		this.tag = tag;
		this.stride = stride;
		this.budget = budget;
		/**
		 * The pending blocks lie in one buffer, reused after each flush (not one allocation each:
		 * their hundreds of megabytes were the workers' garbage), grown by doubling up to the budget.
		 * @type {Buffer | null}
		 */
		this.staging = null;
		this.used = 0;
		/** @type {Map<string, Buffer[]>} per bucket, the pending blocks (views of staging) */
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

	/** Appends the rows `indices` of `rows` (a Uint32Array over them: rowWords) to `bucket`. */
	append(bucket, rows, indices) {
		const count = indices.length;
		if (count === 0) return;
		const block = this.block(bucket, count);
		gatherRows(
			rows,
			new Uint32Array(block.buffer, block.byteOffset + 8, count * (this.stride >>> 2)),
			indices,
			this.stride >>> 2,
		);
	}

	/**
	 * Appends `count` rows, the bytes `rows`, to `bucket`; with a budget of 0, writes them at once
	 * from `rows` (no copy: for callers whose runs are large, as a decoded chunk's are).
	 */
	appendRows(bucket, rows, count) {
		if (count === 0) return;
		if (this.budget > 0) {
			this.block(bucket, count).set(rows, 8);
			return;
		}
		writeParts(this.fdOf(bucket), [writeHead(Buffer.allocUnsafe(8), count), rows]);
		this.counts.set(bucket, (this.counts.get(bucket) ?? 0) + count);
	}

	/** Room for a block of `count` rows of `bucket`, its header written, for the caller to fill. */
	block(bucket, count) {
		const size = 8 + count * this.stride;
		if (this.pendingBytes + size > this.budget) this.flush();
		if (this.used + size > (this.staging?.length ?? 0)) {
			// Pending blocks keep their views of the buffer they were made in until they are written.
			const capacity = Math.max(size, Math.min(this.budget, 2 * (this.staging?.length ?? 1 << 19)));
			this.staging = Buffer.allocUnsafeSlow(capacity); // not pooled: byte offset 0, for Uint32 views
			this.used = 0;
		}
		const block = writeHead(this.staging.subarray(this.used, this.used + size), count);
		this.used += size;
		this.pendingBytes += size;
		if (!this.pending.has(bucket)) this.pending.set(bucket, []);
		this.pending.get(bucket).push(block);
		this.counts.set(bucket, (this.counts.get(bucket) ?? 0) + count);
		return block;
	}

	flush() {
		for (const [bucket, blocks] of this.pending) writeParts(this.fdOf(bucket), blocks); // one system call a bucket
		this.pending.clear();
		this.pendingBytes = 0;
		this.used = 0; // every view of the buffer is written: it is free again
	}

	fdOf(bucket) {
		let fd = this.fds.get(bucket);
		if (fd === undefined) this.fds.set(bucket, (fd = openSync(this.fileOf(bucket), 'a')));
		return fd;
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

/** A block's head at the start of `block` (a Buffer): its row count (u32) and 4 zero bytes. */
function writeHead(block, count) {
	block.writeUInt32LE(count, 0);
	block.writeUInt32LE(0, 4);
	return block;
}

/**
 * Walks the blocks of `files` in order: `read(fd, count, at, file)` reads (or skips) the `count`
 * rows that start at byte `at` of the open file.
 */
function eachBlock(files, read) {
	const head = Buffer.alloc(8);
	for (const file of files) {
		const fd = openSync(file, 'r');
		try {
			const size = fstatSync(fd).size;
			for (let at = 0; at < size;) {
				readSync(fd, head, 0, 8, at);
				const count = head.readUInt32LE(0);
				at += 8;
				at += read(fd, count, at, file);
			}
		} finally {
			closeSync(fd);
		}
	}
}

/** Calls `onBlock(rows, count, block)` for each block of each file (numbered from 0), one block in memory at a time. */
export function forEachBlock(files, stride, onBlock) {
	let block = 0;
	eachBlock(files, (fd, count, at) => {
		const rows = new Uint8Array(count * stride);
		readSync(fd, rows, 0, rows.byteLength, at);
		onBlock(rows, count, block++);
		return rows.byteLength;
	});
}

/** Reads every block of `files` (`total` rows of `stride` bytes) into `rows`, one buffer of rows. */
export function readSpill(files, stride, total, rows) {
	let start = 0;
	eachBlock(files, (fd, count, at, file) => {
		if (start + count > total)
			throw new Error(`x3d-pack: spill ${file} holds more than ${total} points`);
		const bytes = count * stride;
		readSync(fd, rows, start * stride, bytes, at);
		start += count;
		return bytes;
	});
	if (start !== total)
		throw new Error(`x3d-pack: spill files hold ${start} points, ${total} expected`);
	return rows;
}
