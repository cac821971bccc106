// Image error of a frame against the reference frame of the same condition, on
// the 8-bit sRGB values the canvas shows: the root-mean-square difference over
// the RGB channels (0–255), and the fraction of pixels where some channel differs
// by more than `threshold` (2, i.e. 2/255, by default), PSNR from that RMSE, and
// SSIM (Wang et al. 2004) on the luma, for frames of a known width. On a black
// background (the bench's) it also tells where the error is: RMSE and PSNR over
// the foreground only (pixels that either frame draws, so that an empty sky
// does not dilute the error), holes (reference pixels the frame leaves black)
// and spill (pixels the frame draws where the reference is black), both as
// fractions of the reference's drawn pixels. For frames of a known width it
// also gives the RMSE and PSNR of their 4 × 4 block means (the frames at a
// quarter of their resolution: 320×180 for 1280×720, about the thesis's
// 320×200 canvas): where single points are single pixels, which pixels they
// light is a speckle that no other set of points reproduces, and the
// full-resolution PSNR mostly measures that speckle; the block means measure
// what the points show at a size a viewer resolves. Runs in the page and in Node.

/**
 * Accumulates the error over several frame pairs (RGBA8, same size).
 * @param {number} [threshold] largest channel difference still counted as equal
 */
export function createImageError(threshold = 2, { width = 0 } = {}) {
	let ssimSum = 0;
	let ssimFrames = 0;
	let squared = 0;
	let channels = 0;
	let differing = 0;
	let pixels = 0;
	let foregroundSquared = 0;
	let foreground = 0;
	let drawn = 0;
	let holes = 0;
	let spill = 0;
	let blockSquared = 0;
	let blockChannels = 0;
	return {
		add(image, reference) {
			if (image.length !== reference.length) {
				throw new Error(`image error: ${image.length} bytes against ${reference.length}`);
			}
			for (let i = 0; i < image.length; i += 4) {
				const dr = image[i] - reference[i];
				const dg = image[i + 1] - reference[i + 1];
				const db = image[i + 2] - reference[i + 2];
				const d2 = dr * dr + dg * dg + db * db;
				squared += d2;
				if (Math.max(Math.abs(dr), Math.abs(dg), Math.abs(db)) > threshold) differing++;
				const lit = image[i] > 0 || image[i + 1] > 0 || image[i + 2] > 0;
				const referenceLit = reference[i] > 0 || reference[i + 1] > 0 || reference[i + 2] > 0;
				if (lit || referenceLit) {
					foregroundSquared += d2;
					foreground++;
				}
				if (referenceLit) {
					drawn++;
					if (!lit) holes++;
				} else if (lit) spill++;
			}
			channels += (image.length / 4) * 3;
			pixels += image.length / 4;
			if (width > 0) {
				ssimSum += ssim(image, reference, width);
				ssimFrames++;
				const blocks = blockError(image, reference, width);
				blockSquared += blocks.squared;
				blockChannels += blocks.channels;
			}
			return this;
		},
		/**
		 * @returns {{ rmse: number, psnr: number, ssim: number, differing: number,
		 *   foregroundRmse: number, foregroundPsnr: number, holes: number, spill: number,
		 *   blockRmse: number, blockPsnr: number }} differing as a fraction of pixels; PSNR in dB
		 *   (Infinity for equal images); SSIM the mean over frames and the block error over the
		 *   frames' 4 × 4 block means (NaN without a width)
		 */
		result() {
			const rmse = channels ? Math.sqrt(squared / channels) : NaN;
			const foregroundRmse = foreground ? Math.sqrt(foregroundSquared / (foreground * 3)) : 0;
			const blockRmse = blockChannels ? Math.sqrt(blockSquared / blockChannels) : NaN;
			return {
				rmse,
				psnr: psnr(rmse),
				ssim: ssimFrames ? ssimSum / ssimFrames : NaN,
				differing: pixels ? differing / pixels : NaN,
				foregroundRmse,
				foregroundPsnr: psnr(foregroundRmse),
				holes: drawn ? holes / drawn : 0,
				spill: drawn ? spill / drawn : 0,
				blockRmse,
				blockPsnr: blockChannels ? psnr(blockRmse) : NaN,
			};
		},
	};
}

/** PSNR of 8-bit images from their RMSE: 20 · log10(255 / RMSE) dB. */
export function psnr(rmse) {
	return rmse === 0 ? Infinity : 20 * Math.log10(255 / rmse);
}

/** The edge in pixels of the blocks whose means blockError compares. */
export const BLOCK = 4;

/**
 * Squared differences of the RGB means of the BLOCK × BLOCK blocks of two RGBA8 frames (a
 * partial last row or column of blocks left out), and how many block channels they sum.
 */
export function blockError(image, reference, width) {
	const height = image.length / 4 / width;
	const across = Math.floor(width / BLOCK);
	const down = Math.floor(height / BLOCK);
	const n = BLOCK * BLOCK;
	let squared = 0;
	for (let by = 0; by < down; by++)
		for (let bx = 0; bx < across; bx++)
			for (let c = 0; c < 3; c++) {
				let d = 0;
				for (let y = by * BLOCK; y < (by + 1) * BLOCK; y++)
					for (let x = bx * BLOCK; x < (bx + 1) * BLOCK; x++) {
						const i = (y * width + x) * 4 + c;
						d += image[i] - reference[i];
					}
				squared += (d / n) ** 2;
			}
	return { squared, channels: across * down * 3 };
}

/** SSIM's window edge and step in pixels, and its constants for 8-bit values (Wang et al.'s K1, K2). */
const WINDOW = 8;
const STEP = 4;
const C1 = (0.01 * 255) ** 2;
const C2 = (0.03 * 255) ** 2;

/**
 * Mean SSIM of two RGBA8 frames on their luma (Rec. 601 weights), over 8 × 8
 * windows every 4 pixels with uniform weights (Wang et al. 2004; their Gaussian
 * window smooths more, the structure term is the same).
 */
export function ssim(image, reference, width) {
	const height = image.length / 4 / width;
	const luma = (data) => {
		const y = new Float64Array(width * height);
		for (let i = 0; i < y.length; i++)
			y[i] = 0.299 * data[i * 4] + 0.587 * data[i * 4 + 1] + 0.114 * data[i * 4 + 2];
		return y;
	};
	const a = luma(image);
	const b = luma(reference);
	const n = WINDOW * WINDOW;
	let sum = 0;
	let windows = 0;
	for (let y0 = 0; y0 + WINDOW <= height; y0 += STEP) {
		for (let x0 = 0; x0 + WINDOW <= width; x0 += STEP) {
			let sa = 0;
			let sb = 0;
			let saa = 0;
			let sbb = 0;
			let sab = 0;
			for (let y = y0; y < y0 + WINDOW; y++) {
				for (let x = x0; x < x0 + WINDOW; x++) {
					const va = a[y * width + x];
					const vb = b[y * width + x];
					sa += va;
					sb += vb;
					saa += va * va;
					sbb += vb * vb;
					sab += va * vb;
				}
			}
			const ma = sa / n;
			const mb = sb / n;
			const va = saa / n - ma * ma;
			const vb = sbb / n - mb * mb;
			const cov = sab / n - ma * mb;
			sum += ((2 * ma * mb + C1) * (2 * cov + C2)) / ((ma * ma + mb * mb + C1) * (va + vb + C2));
			windows++;
		}
	}
	return windows ? sum / windows : NaN;
}
