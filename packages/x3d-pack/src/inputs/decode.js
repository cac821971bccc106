// Worker side of the readers: one chunk of an input to columns.
import { openSync, readSync, closeSync } from 'node:fs';
import { createRequire } from 'node:module';
import { recordsToColumns } from './records.js';
import { lasStride } from '../rows.js';
import { InputError } from './errors.js';
import { decodePLYChunk } from './ply.js';
import { decodeTextChunk } from './text.js';

const require = createRequire(import.meta.url);
let lazPerfPromise = null;
/** One laz-perf (WASM) instance per worker. */
function lazPerf() {
	lazPerfPromise ??= require('laz-perf').createLazPerf();
	return lazPerfPromise;
}

/** Reusable WASM buffers of a worker. */
const heap = { input: 0, inputSize: 0, output: 0, outputSize: 0 };

function wasmBuffer(LazPerf, which, size) {
	if (heap[`${which}Size`] >= size) return heap[which];
	if (heap[which]) LazPerf._free(heap[which]);
	heap[which] = LazPerf._malloc(size);
	heap[`${which}Size`] = size;
	return heap[which];
}

function readBytes(path, offset, length) {
	const fd = openSync(path, 'r');
	try {
		const bytes = Buffer.allocUnsafe(length);
		const got = readSync(fd, bytes, 0, length, offset);
		return got === length ? bytes : bytes.subarray(0, got);
	} finally {
		closeSync(fd);
	}
}

/**
 * The point records of one LAS/LAZ chunk (laz-perf's ChunkDecoder for LAZ), one every
 * lasStride(recordLength) bytes (the record padded to 4 bytes: rows.js).
 * @returns {Promise<Uint8Array>} `chunk.count` records; a view of WASM memory for LAZ, valid until the next call
 */
export async function decodeRecords(source, chunk) {
	const compressedBytes = readBytes(source.path, chunk.offset, chunk.bytes);
	if (compressedBytes.length < chunk.bytes)
		throw new InputError(
			source.file,
			`the file ends inside the points: ${chunk.bytes} bytes of points from byte ${chunk.offset}, ${compressedBytes.length} there`,
			{ byte: chunk.offset + compressedBytes.length },
		);
	const length = source.recordLength;
	const stride = lasStride(length);
	if (!source.compressed) return padRecords(compressedBytes, chunk.count, length, stride);
	const LazPerf = await lazPerf();
	const input = wasmBuffer(LazPerf, 'input', chunk.bytes + 64);
	const output = wasmBuffer(LazPerf, 'output', chunk.count * stride);
	LazPerf.HEAPU8.set(compressedBytes, input);
	LazPerf.HEAPU8.fill(0, input + chunk.bytes, input + chunk.bytes + 64);
	const decoder = new LazPerf.ChunkDecoder();
	try {
		decoder.open(source.format, length, input);
		for (let i = 0; i < chunk.count; i++) decoder.getPoint(output + i * stride);
	} catch (error) {
		throw new InputError(
			source.file,
			`LAZ chunk of ${chunk.count} points at byte ${chunk.offset} does not decode (${error?.message ?? error})`,
			{ byte: chunk.offset },
		);
	} finally {
		decoder.delete();
	}
	return LazPerf.HEAPU8.subarray(output, output + chunk.count * stride);
}

/** LAS records as the file stores them, one every `stride` bytes (aligned, in memory of their own). */
function padRecords(bytes, count, length, stride) {
	const rows = new Uint8Array(count * stride);
	if (stride === length) rows.set(bytes.subarray(0, count * length));
	else
		for (let i = 0; i < count; i++)
			rows.set(bytes.subarray(i * length, (i + 1) * length), i * stride);
	return rows;
}

/**
 * One chunk of any input as columns.
 * @returns {Promise<import('../columns.js').Columns>}
 */
export async function decodeChunk(source, chunk, specs) {
	switch (source.kind) {
		case 'las':
			return recordsToColumns(
				await decodeRecords(source, chunk),
				chunk.count,
				source,
				specs,
				lasStride(source.recordLength),
			);
		case 'ply':
			return decodePLYChunk(source, chunk, specs, readBytes);
		case 'text':
			return decodeTextChunk(source, chunk, specs, readBytes);
		case 'memory':
			return chunk.columns;
		default:
			throw new Error(`x3d-pack: unknown source kind ${source.kind}`);
	}
}
