// The chunk table of a LAZ file: where each chunk of compressed points starts
// and (for variable chunks) how many points it holds. laz-perf decodes a chunk
// given its bytes (ChunkDecoder) but does not read this table, and without it
// the chunks cannot be handed to several workers. The table is a few bytes per
// chunk, coded with LASzip's arithmetic coder and integer compressor
// (LASzip: lasreadpoint.cpp read_chunk_table, arithmeticdecoder.cpp,
// arithmeticmodel.cpp, integercompressor.cpp); only the parts the table uses
// are here. The points themselves are always decoded by laz-perf.

const AC_MIN_LENGTH = 0x01000000;
const BM_LENGTH_SHIFT = 13;
const BM_MAX_COUNT = 1 << BM_LENGTH_SHIFT;
const DM_LENGTH_SHIFT = 15;
const DM_MAX_COUNT = 1 << DM_LENGTH_SHIFT;

class BitModel {
	constructor() {
		this.bit0Count = 1;
		this.bitCount = 2;
		this.bit0Prob = 1 << (BM_LENGTH_SHIFT - 1);
		this.updateCycle = 4;
		this.bitsUntilUpdate = 4;
	}

	update() {
		if ((this.bitCount += this.updateCycle) > BM_MAX_COUNT) {
			this.bitCount = (this.bitCount + 1) >>> 1;
			this.bit0Count = (this.bit0Count + 1) >>> 1;
			if (this.bit0Count === this.bitCount) ++this.bitCount;
		}
		const scale = Math.floor(0x80000000 / this.bitCount);
		this.bit0Prob = Math.floor((this.bit0Count * scale) / 2 ** (31 - BM_LENGTH_SHIFT));
		this.updateCycle = (5 * this.updateCycle) >>> 2;
		if (this.updateCycle > 64) this.updateCycle = 64;
		this.bitsUntilUpdate = this.updateCycle;
	}
}

class SymbolModel {
	constructor(symbols) {
		this.symbols = symbols;
		this.lastSymbol = symbols - 1;
		if (symbols > 16) {
			let tableBits = 3;
			while (symbols > 1 << (tableBits + 2)) ++tableBits;
			this.tableSize = 1 << tableBits;
			this.tableShift = DM_LENGTH_SHIFT - tableBits;
			this.decoderTable = new Uint32Array(this.tableSize + 2);
		} else {
			this.decoderTable = null;
			this.tableSize = 0;
			this.tableShift = 0;
		}
		this.distribution = new Uint32Array(symbols);
		this.symbolCount = new Uint32Array(symbols).fill(1);
		this.totalCount = 0;
		this.updateCycle = symbols;
		this.update();
		this.symbolsUntilUpdate = this.updateCycle = (symbols + 6) >>> 1;
	}

	update() {
		const { symbols, symbolCount, distribution, decoderTable } = this;
		if ((this.totalCount += this.updateCycle) > DM_MAX_COUNT) {
			this.totalCount = 0;
			for (let n = 0; n < symbols; n++)
				this.totalCount += symbolCount[n] = (symbolCount[n] + 1) >>> 1;
		}
		let sum = 0;
		let s = 0;
		const scale = Math.floor(0x80000000 / this.totalCount);
		for (let k = 0; k < symbols; k++) {
			distribution[k] = Math.floor((scale * sum) / 2 ** (31 - DM_LENGTH_SHIFT));
			sum += symbolCount[k];
			if (decoderTable) {
				const w = distribution[k] >>> this.tableShift;
				while (s < w) decoderTable[++s] = k - 1;
			}
		}
		if (decoderTable) {
			decoderTable[0] = 0;
			while (s <= this.tableSize) decoderTable[++s] = symbols - 1;
		}
		this.updateCycle = (5 * this.updateCycle) >>> 2;
		const maxCycle = (symbols + 6) << 3;
		if (this.updateCycle > maxCycle) this.updateCycle = maxCycle;
		this.symbolsUntilUpdate = this.updateCycle;
	}
}

class ArithmeticDecoder {
	/** @param {Uint8Array} bytes */
	constructor(bytes) {
		this.bytes = bytes;
		this.at = 0;
		this.value = 0;
		for (let i = 0; i < 4; i++) this.value = ((this.value << 8) | this.byte()) >>> 0;
		this.length = 0xffffffff;
	}

	byte() {
		if (this.at >= this.bytes.length) throw new RangeError('the chunk table ends early');
		return this.bytes[this.at++];
	}

	renormalize() {
		do {
			this.value = ((this.value << 8) | this.byte()) >>> 0;
			this.length = (this.length << 8) >>> 0;
		} while (this.length < AC_MIN_LENGTH);
	}

	decodeBit(m) {
		const x = m.bit0Prob * (this.length >>> BM_LENGTH_SHIFT);
		const sym = this.value >= x ? 1 : 0;
		if (sym === 0) {
			this.length = x;
			++m.bit0Count;
		} else {
			this.value -= x;
			this.length -= x;
		}
		if (this.length < AC_MIN_LENGTH) this.renormalize();
		if (--m.bitsUntilUpdate === 0) m.update();
		return sym;
	}

	decodeSymbol(m) {
		let n;
		let sym;
		let x;
		let y = this.length;
		if (m.decoderTable) {
			this.length >>>= DM_LENGTH_SHIFT;
			const dv = Math.floor(this.value / this.length);
			const t = dv >>> m.tableShift;
			sym = m.decoderTable[t];
			n = m.decoderTable[t + 1] + 1;
			while (n > sym + 1) {
				const k = (sym + n) >>> 1;
				if (m.distribution[k] > dv) n = k;
				else sym = k;
			}
			x = m.distribution[sym] * this.length;
			if (sym !== m.lastSymbol) y = m.distribution[sym + 1] * this.length;
		} else {
			x = sym = 0;
			this.length >>>= DM_LENGTH_SHIFT;
			n = m.symbols;
			let k = n >>> 1;
			do {
				const z = this.length * m.distribution[k];
				if (z > this.value) {
					n = k;
					y = z;
				} else {
					sym = k;
					x = z;
				}
			} while ((k = (sym + n) >>> 1) !== sym);
		}
		this.value -= x;
		this.length = y - x;
		if (this.length < AC_MIN_LENGTH) this.renormalize();
		++m.symbolCount[sym];
		if (--m.symbolsUntilUpdate === 0) m.update();
		return sym;
	}

	readBits(bits) {
		if (bits > 19) {
			const low = this.readShort();
			const high = this.readBits(bits - 16);
			return (high * 65536 + low) >>> 0;
		}
		this.length >>>= bits;
		const sym = Math.floor(this.value / this.length);
		this.value -= this.length * sym;
		if (this.length < AC_MIN_LENGTH) this.renormalize();
		return sym;
	}

	readShort() {
		return this.readBits(16);
	}
}

/** LASzip's IntegerCompressor(decoder, 32 bits, 2 contexts), decompression only. */
class IntegerDecompressor {
	constructor(decoder, contexts) {
		this.decoder = decoder;
		this.bitsHigh = 8;
		this.corrBits = 32;
		this.mBits = Array.from({ length: contexts }, () => new SymbolModel(this.corrBits + 1));
		this.mCorrector = [new BitModel()];
		for (let i = 1; i <= this.corrBits; i++)
			this.mCorrector[i] = new SymbolModel(i <= this.bitsHigh ? 1 << i : 1 << this.bitsHigh);
	}

	decompress(prediction, context) {
		return (prediction + this.corrector(this.mBits[context])) | 0;
	}

	corrector(mBits) {
		const d = this.decoder;
		const k = d.decodeSymbol(mBits);
		if (k === 0) return d.decodeBit(this.mCorrector[0]);
		if (k >= 32) return -0x80000000;
		let c;
		if (k <= this.bitsHigh) c = d.decodeSymbol(this.mCorrector[k]);
		else {
			const k1 = k - this.bitsHigh;
			c = d.decodeSymbol(this.mCorrector[k]);
			const c1 = d.readBits(k1);
			c = c * 2 ** k1 + c1;
		}
		if (c >= 2 ** (k - 1)) c += 1;
		else c -= 2 ** k - 1;
		return c;
	}
}

/**
 * Decodes the chunk table entries that follow its 8-byte head (version, count).
 * @param {Uint8Array} bytes  the table after the head
 * @param {number} chunkCount
 * @param {boolean} variable  chunk_size is 2³²−1: each entry has its point count too
 * @returns {{ counts: number[] | null, sizes: number[] }}  per chunk: points, bytes
 */
export function decodeChunkTable(bytes, chunkCount, variable) {
	const decoder = new ArithmeticDecoder(bytes);
	const ic = new IntegerDecompressor(decoder, 2);
	const counts = variable ? [] : null;
	const sizes = [];
	for (let i = 0; i < chunkCount; i++) {
		if (variable) counts.push(ic.decompress(i ? counts[i - 1] : 0, 0));
		sizes.push(ic.decompress(i ? sizes[i - 1] : 0, 1));
	}
	return { counts, sizes };
}
