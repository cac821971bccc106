// Image error of a frame against the reference frame of the same condition, on
// the 8-bit sRGB values the canvas shows: the root-mean-square difference over
// the RGB channels (0–255), the PSNR that is (20·log10(255 / RMSE) dB, ∞ for
// equal images), and the fraction of pixels where some channel differs
// by more than `threshold` (2, i.e. 2/255, by default). Runs in the page and in Node.

/**
 * Accumulates the error over several frame pairs (RGBA8, same size).
 * @param {number} [threshold] largest channel difference still counted as equal
 */
export function createImageError(threshold = 2) {
	let squared = 0;
	let channels = 0;
	let differing = 0;
	let pixels = 0;
	return {
		add(image, reference) {
			if (image.length !== reference.length) {
				throw new Error(`image error: ${image.length} bytes against ${reference.length}`);
			}
			for (let i = 0; i < image.length; i += 4) {
				const dr = image[i] - reference[i];
				const dg = image[i + 1] - reference[i + 1];
				const db = image[i + 2] - reference[i + 2];
				squared += dr * dr + dg * dg + db * db;
				if (Math.max(Math.abs(dr), Math.abs(dg), Math.abs(db)) > threshold) differing++;
			}
			channels += (image.length / 4) * 3;
			pixels += image.length / 4;
			return this;
		},
		/** @returns {{ rmse: number, psnr: number, differing: number }} differing as a fraction of pixels */
		result() {
			const rmse = channels ? Math.sqrt(squared / channels) : NaN;
			return {
				rmse,
				psnr: 20 * Math.log10(255 / rmse),
				differing: pixels ? differing / pixels : NaN,
			};
		},
	};
}
