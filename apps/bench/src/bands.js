#!/usr/bin/env node
// Where a budget frame's error lies: PSNR in horizontal bands of rows (the
// horizon at the top, the ground near the camera at the bottom), full
// resolution and over 4 × 4 blocks, of each budget frame a report folder holds
// (`pnpm bench -- … --images` saves the middle frame of each budget and the
// full draw's) against the full draw's frame.
//
//   node apps/bench/src/bands.js <report folder> [--rows 50]
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { createImageError } from './image-error.js';
import { decodePNG } from './png.js';

const { values, positionals } = parseArgs({
	allowPositionals: true,
	options: { rows: { type: 'string', default: '50' } },
});
if (positionals.length !== 1) {
	console.error('usage: node apps/bench/src/bands.js <report folder> [--rows 50]');
	process.exit(2);
}
const dir = positionals[0];
const rows = Number(values.rows);
const full = decodePNG(readFileSync(join(dir, 'budget-full.png')));
const lit = (data, y) => {
	for (let i = y * full.width * 4; i < (y + 1) * full.width * 4; i += 4)
		if (data[i] || data[i + 1] || data[i + 2]) return true;
	return false;
};
// Bands from the first row the full draw lights (the horizon) down.
let top = 0;
while (top < full.height && !lit(full.data, top)) top++;
const fixed = (v) => (Number.isFinite(v) ? v.toFixed(1) : '∞');
for (const file of readdirSync(dir)
	.filter((f) => /^budget-.+\.png$/.test(f) && f !== 'budget-full.png')
	.sort()) {
	const frame = decodePNG(readFileSync(join(dir, file)));
	const whole = createImageError(2, { width: full.width }).add(frame.data, full.data).result();
	const bands = [];
	for (let y = top; y + rows <= full.height; y += rows) {
		const span = [y * full.width * 4, (y + rows) * full.width * 4];
		const band = createImageError(2, { width: full.width })
			.add(frame.data.subarray(...span), full.data.subarray(...span))
			.result();
		bands.push(`${y}:${fixed(band.psnr)}/${fixed(band.blockPsnr)}`);
	}
	console.log(
		`${file}: PSNR ${fixed(whole.psnr)} dB, over 4 × 4 blocks ${fixed(whole.blockPsnr)} dB`,
	);
	console.log(
		`  by band of ${rows} rows from row ${top} (first row: PSNR / over blocks): ${bands.join(' ')}`,
	);
}
