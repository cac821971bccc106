// Read-back pixels on the Node side: RGBA8, row 0 at the top (screen order).

export class Pixels {
	/** @param {{ width: number, height: number, data: string | Uint8Array }} image data as base64 or bytes */
	constructor({ width, height, data }) {
		this.width = width;
		this.height = height;
		this.data = typeof data === 'string' ? new Uint8Array(Buffer.from(data, 'base64')) : data;
		if (this.data.length !== width * height * 4) {
			throw new Error(`Pixels: ${this.data.length} bytes for ${width}×${height}`);
		}
	}

	/** [r, g, b, a] at integer pixel (x, y), y down. */
	at(x, y) {
		const i = (y * this.width + x) * 4;
		return [this.data[i], this.data[i + 1], this.data[i + 2], this.data[i + 3]];
	}

	/** Pixels for which `test([r, g, b, a], x, y)` holds. */
	*where(test) {
		for (let y = 0; y < this.height; y++) {
			for (let x = 0; x < this.width; x++) {
				const rgba = this.at(x, y);
				if (test(rgba, x, y)) yield { x, y, rgba };
			}
		}
	}

	count(test) {
		let n = 0;
		for (const _ of this.where(test)) n++;
		return n;
	}

	/** Bounding box { minX, minY, maxX, maxY, width, height } of pixels passing `test`, or null. */
	bounds(test) {
		let minX = Infinity;
		let minY = Infinity;
		let maxX = -Infinity;
		let maxY = -Infinity;
		for (const { x, y } of this.where(test)) {
			if (x < minX) minX = x;
			if (y < minY) minY = y;
			if (x > maxX) maxX = x;
			if (y > maxY) maxY = y;
		}
		if (minX === Infinity) return null;
		return { minX, minY, maxX, maxY, width: maxX - minX + 1, height: maxY - minY + 1 };
	}
}

/** Pixel differs from `background` ([r, g, b]) by more than `tolerance` in any channel. */
export const notBackground =
	(background = [0, 0, 0], tolerance = 8) =>
	([r, g, b]) =>
		Math.abs(r - background[0]) > tolerance ||
		Math.abs(g - background[1]) > tolerance ||
		Math.abs(b - background[2]) > tolerance;
