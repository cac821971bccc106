// The bench's plan and data: options, the grid and its order, frame times, the
// point clouds made from the survey, the X3D scene, PNGs, image error, the
// Pareto front and the baseline ratios. Expected values are worked out by hand.
import { deflateSync, inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { allNodeTypes, NodeRegistry, parseX3D } from '@pointprops/x3d-loader/core';
import {
	conditionKey,
	DEFAULT_GRID,
	errorTimes,
	frameTimes,
	FULL_GRID,
	parseOptions,
	sceneGroups,
} from '../../apps/bench/src/sweep.js';
import {
	boundsOf,
	dequantize,
	quantize,
	randomSubset,
	resampleSurvey,
	seededRandom,
} from '../../apps/bench/src/cloud.js';
import { cameraPath, benchScene } from '../../apps/bench/src/scene.js';
import { crc32, decodePNG, encodePNG, greyCircle } from '../../apps/bench/src/png.js';
import { createImageError, psnr, ssim } from '../../apps/bench/src/image-error.js';
import { fitModels, paretoFront } from '../../apps/bench/src/analysis.js';
import { featureRatios, VARIANTS } from '../../apps/bench/src/baselines.js';

describe('options and grid', () => {
	it('defaults to the CI grid and takes the thesis grid with --full (through pnpm’s literal --)', () => {
		const defaults = parseOptions([]);
		expect(defaults.grid).toEqual({ ...DEFAULT_GRID });
		expect(defaults.baselinePoints).toBe(100000);
		expect(defaults.rounds * defaults.frames).toBe(15);
		const full = parseOptions(['--', '--full', '--rounds', '4']);
		expect(full.grid.points).toEqual([1146222, 2292445, 5731114, 11462229]);
		expect(full.grid.textures).toEqual([0, 96, 192, 480, 960, 2400, 4800]);
		expect(full.grid).toEqual({ ...FULL_GRID });
		expect(full.rounds).toBe(4);
		expect(full.baselinePoints).toBe(1146222);
		const custom = parseOptions(['--points', '1000, 2000', '--lights', '1', '--frames', '4']);
		expect(custom.grid.points).toEqual([1000, 2000]);
		expect(custom.grid.lights).toEqual([1]);
		expect(custom.frames).toBe(4);
	});

	it('rejects bad values with the option’s name', () => {
		expect(() => parseOptions(['--frames', '2.5'])).toThrow(/--frames/);
		expect(() => parseOptions(['--rounds', '0'])).toThrow(/--rounds/);
		expect(() => parseOptions(['--attenuation', '1,0'])).toThrow(/--attenuation/);
		expect(parseOptions(['--attenuation', '1 0 0.5']).attenuation).toEqual([1, 0, 0.5]);
		expect(() => parseOptions(['--lights', '2'])).toThrow(/--lights/);
		expect(() => parseOptions(['--points', 'many'])).toThrow(/many/);
		expect(() => parseOptions(['--bogus'])).toThrow();
	});

	it('samples the path once a second for 10 frames over 10 s, later rounds in between', () => {
		expect(frameTimes({ rounds: 1, frames: 10, duration: 10 })).toEqual([
			[0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5],
		]);
		const two = frameTimes({ rounds: 2, frames: 2, duration: 10 });
		expect(two).toEqual([
			[1.25, 6.25],
			[3.75, 8.75],
		]);
		expect(errorTimes({ errorFrames: 2, duration: 10 })).toEqual([2.5, 7.5]);
		expect(errorTimes({ errorFrames: 0, duration: 10 })).toEqual([]);
	});

	it('runs the largest point count first (the reference), one scene per points × texture', () => {
		const groups = sceneGroups({
			points: [20, 100, 50],
			scales: [1, 30],
			textures: [0, 96],
			lights: [0, 1],
		});
		expect(groups.map((g) => [g.points, g.texture])).toEqual([
			[100, 0],
			[100, 96],
			[50, 0],
			[50, 96],
			[20, 0],
			[20, 96],
		]);
		expect(groups[0].conditions).toEqual([
			{ scale: 1, light: 0 },
			{ scale: 30, light: 0 },
			{ scale: 1, light: 1 },
			{ scale: 30, light: 1 },
		]);
		expect(conditionKey({ points: 5, scale: 10, texture: 96, light: 1 })).toBe('5|10|96|1');
	});
});

describe('point clouds from the survey', () => {
	const survey = () => {
		// 10 points on a line in x, with y and z spread, and distinct colours.
		const positions = [];
		for (let i = 0; i < 10; i++) positions.push(i, 2 * (i % 3), -i / 2);
		const box = boundsOf(positions);
		return {
			positions,
			box,
			codes: quantize(positions, box),
			colors: Uint8Array.from({ length: 30 }, (_, i) => i),
		};
	};

	it('quantises over the box to ±32767/2 (rounded: −16383…16384) and decodes within half a step', () => {
		const { positions, box, codes } = survey();
		expect(box.center).toEqual([4.5, 2, -2.25]);
		expect(box.size).toEqual([9, 4, 4.5]);
		expect(Math.min(...codes)).toBe(-16383); // round(−16383.5), as the fixture's codes
		expect(Math.max(...codes)).toBe(16384);
		const decoded = dequantize(codes, box);
		decoded.forEach((value, i) => {
			const step = box.size[i % 3] / 32767;
			expect(Math.abs(value - positions[i])).toBeLessThanOrEqual(step / 2 + 1e-12);
		});
	});

	it('a smaller count is a random subset in scan order; the same seed gives the same subset', () => {
		const { codes, colors } = survey();
		const subset = resampleSurvey({ codes, colors }, 4, { seed: 7 });
		expect(subset.codes.length).toBe(12);
		const indices = Array.from({ length: 4 }, (_, i) => subset.colors[i * 3] / 3);
		expect(indices.every(Number.isInteger)).toBe(true);
		expect([...indices].sort((a, b) => a - b)).toEqual(indices); // ascending
		expect(new Set(indices).size).toBe(4);
		for (const [j, index] of indices.entries()) {
			expect(Array.from(subset.codes.slice(j * 3, j * 3 + 3))).toEqual(
				Array.from(codes.slice(index * 3, index * 3 + 3)),
			);
		}
		expect(resampleSurvey({ codes, colors }, 4, { seed: 7 })).toEqual(subset);
		expect(resampleSurvey({ codes, colors }, 4, { seed: 8 })).not.toEqual(subset);
	});

	it('a larger count is the survey, then shifted copies within the jitter, then a partial copy', () => {
		const { codes, colors } = survey();
		const jitter = [100, 50, 0];
		const grown = resampleSurvey({ codes, colors }, 25, { seed: 3, jitter });
		expect(grown.codes.length).toBe(75);
		expect(Array.from(grown.codes.slice(0, 30))).toEqual(Array.from(codes)); // copy 0 as it is
		expect(Array.from(grown.colors.slice(30, 60))).toEqual(Array.from(colors));
		let moved = 0;
		for (let i = 10; i < 20; i++) {
			for (let k = 0; k < 3; k++) {
				const shift = grown.codes[i * 3 + k] - codes[(i - 10) * 3 + k];
				const clamped = Math.abs(codes[(i - 10) * 3 + k]) === 16384;
				if (!clamped) expect(Math.abs(shift)).toBeLessThanOrEqual(jitter[k]);
				if (shift !== 0) moved++;
			}
		}
		expect(moved).toBeGreaterThan(10);
		// The last 5 points are a subset of the survey (found by their colours), shifted too.
		for (let i = 20; i < 25; i++) {
			const source = grown.colors[i * 3] / 3;
			expect(Number.isInteger(source)).toBe(true);
			expect(grown.codes[i * 3 + 2]).toBe(codes[source * 3 + 2]); // no vertical jitter
			expect(Math.abs(grown.codes[i * 3] - codes[source * 3])).toBeLessThanOrEqual(jitter[0]);
		}
	});

	it('randomSubset picks k distinct indices, ascending', () => {
		const picked = Array.from(randomSubset(1000, 100, seededRandom(1)));
		expect(new Set(picked).size).toBe(100);
		expect(picked).toEqual([...picked].sort((a, b) => a - b));
		expect(Math.max(...picked)).toBeLessThan(1000);
		expect(Array.from(randomSubset(3, 5, seededRandom(1)))).toEqual([0, 1, 2]);
	});
});

describe('the bench scene', () => {
	it('puts Listing 3.3’s camera on the thesis’s own box exactly', () => {
		const path = cameraPath({
			center: [247.080001831, 126.869995117, -19.8899993896],
			size: [563.619995117, 505.299987793, 84.7600021362],
		});
		[387.5, 357.91, 20.45].forEach((v, k) => expect(path.position[k]).toBeCloseTo(v, 9));
		[-352.4, -454.98, -9.74].forEach((v, k) => expect(path.travel[k]).toBeCloseTo(v, 9));
		expect(path.cycleInterval).toBe(10);
	});

	it('scales the path with another box', () => {
		const path = cameraPath({ center: [0, 0, 0], size: [2, 2, 2] });
		// Listing 3.3 starts at x fraction (387.5 − (247.08 − 281.81)) / 563.62 = 0.74914.
		expect(path.position[0]).toBeCloseTo(
			-1 + 2 * ((387.5 - (247.080001831 - 563.619995117 / 2)) / 563.619995117),
			12,
		);
		expect(path.travel[1]).toBeCloseTo((2 * -454.98) / 505.299987793, 12);
	});

	it('is X3D the loader’s parser reads: BinaryGeometry, PointProperties, animation and ROUTEs', () => {
		const path = cameraPath({ center: [10, 20, 5], size: [100, 50, 10] });
		const text = benchScene({
			count: 1234,
			box: { center: [10, 20, 5], size: [100, 50, 10] },
			coord: 'c.bin',
			color: 'k.bin',
			texture: 'circle-96.png',
			scale: 20,
			path,
		});
		const document = parseX3D(text, { url: 'bench.x3d', registry: new NodeRegistry(allNodeTypes) });
		const scene = document.scenes[0];
		const all = [];
		const walk = (node) => {
			all.push(node);
			for (const child of node.childNodes()) walk(child);
		};
		walk(scene.root);
		const byType = (type) => all.find((n) => n.type === type);
		const geometry = byType('BinaryGeometry').fields;
		expect(Array.from(geometry.vertexCount)).toEqual([1234]);
		expect(geometry.primType).toEqual(['POINTS']);
		expect(geometry.coordType).toBe('Int16');
		expect(Array.from(geometry.size)).toEqual([100, 50, 10]);
		const properties = byType('PointProperties').fields;
		expect([
			properties.pointSizeScaleFactor,
			properties.pointSizeMinValue,
			properties.pointSizeMaxValue,
		]).toEqual([20, 1, 20]);
		expect(Array.from(properties.attenuation)).toEqual([1, 0, 0.01]);
		expect(byType('ImageTexture').fields.url).toEqual(['circle-96.png']);
		expect(byType('TimeSensor').fields.cycleInterval).toBe(10);
		expect(byType('NavigationInfo').fields.headlight).toBe(false);
		expect(scene.routes.length).toBe(4);
		expect(document.meta.title).toMatch(/1234 points/);
	});
});

describe('PNG, image error, Pareto front, baseline ratios', () => {
	it('encodes PNG chunks with the standard CRC and the pixels deflated row by row', () => {
		expect(crc32(Buffer.from('IEND'))).toBe(0xae426082);
		expect(crc32(Buffer.from('123456789'))).toBe(0xcbf43926);
		const rgba = Uint8Array.from({ length: 2 * 2 * 4 }, (_, i) => i * 7);
		const png = encodePNG(2, 2, rgba);
		expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
		expect(png.readUInt32BE(16)).toBe(2); // IHDR width
		const idatLength = png.readUInt32BE(33);
		expect(png.subarray(37, 41).toString('latin1')).toBe('IDAT');
		const raw = inflateSync(png.subarray(41, 41 + idatLength));
		expect(Array.from(raw)).toEqual([0, ...rgba.slice(0, 8), 0, ...rgba.slice(8)]);
	});

	it('decodes what it encodes, and refuses PNGs it did not write (filtered rows, other formats)', () => {
		const rgba = Uint8Array.from({ length: 5 * 3 * 4 }, (_, i) => (i * 37) % 256);
		const back = decodePNG(encodePNG(5, 3, rgba));
		expect([back.width, back.height]).toEqual([5, 3]);
		expect(Array.from(back.data)).toEqual(Array.from(rgba));
		// The same image with row 1 marked as Sub-filtered (type 1), its checksums redone.
		const png = Buffer.from(encodePNG(5, 3, rgba));
		const idatLength = png.readUInt32BE(33);
		const raw = inflateSync(png.subarray(41, 41 + idatLength));
		raw[21] = 1;
		const data = deflateSync(raw);
		const idat = Buffer.alloc(12 + data.length);
		idat.writeUInt32BE(data.length, 0);
		idat.write('IDAT', 4, 'latin1');
		data.copy(idat, 8);
		idat.writeUInt32BE(crc32(idat.subarray(4, 8 + data.length)), 8 + data.length);
		const filtered = Buffer.concat([png.subarray(0, 33), idat, png.subarray(45 + idatLength)]);
		expect(() => decodePNG(filtered)).toThrow(/row 1 is filtered/);
		expect(() => decodePNG(Buffer.from('not a png'))).toThrow(/not a PNG/);
	});

	it('draws the sprite as an opaque grey disc, transparent corners', () => {
		const sprite = greyCircle(8);
		const alpha = (x, y) => sprite[(y * 8 + x) * 4 + 3];
		expect(alpha(4, 4)).toBe(255);
		expect(alpha(0, 0)).toBe(0);
		expect(sprite[(4 * 8 + 4) * 4]).toBe(200);
	});

	it('image error: RMSE over RGB and the fraction of pixels off by more than 2', () => {
		const reference = new Uint8Array([10, 10, 10, 255, 0, 0, 0, 255]);
		const image = new Uint8Array([13, 10, 6, 0, 0, 2, 0, 255]);
		const { rmse, differing } = createImageError().add(image, reference).result();
		// squared differences 9 + 0 + 16 + 0 + 4 + 0 over 6 channels; alpha ignored
		expect(rmse).toBeCloseTo(Math.sqrt(29 / 6), 12);
		expect(differing).toBe(0.5); // pixel 0 differs by 4; pixel 1 by 2 (not > 2)
		expect(() => createImageError().add(image, reference.subarray(4))).toThrow();
	});

	it('image error on a black background: foreground RMSE, holes and spill', () => {
		// Four pixels: drawn in both (differing by 3 0 0), a hole, spill, black in both.
		const reference = new Uint8Array([
			10, 10, 10, 255, 50, 60, 70, 255, 0, 0, 0, 255, 0, 0, 0, 255,
		]);
		const image = new Uint8Array([13, 10, 10, 255, 0, 0, 0, 255, 1, 0, 0, 255, 0, 0, 0, 255]);
		const error = createImageError().add(image, reference).result();
		const squared = 9 + 50 ** 2 + 60 ** 2 + 70 ** 2 + 1;
		expect(error.rmse).toBeCloseTo(Math.sqrt(squared / 12), 12);
		expect(error.foregroundRmse).toBeCloseTo(Math.sqrt(squared / 9), 12);
		expect(error.foregroundPsnr).toBeCloseTo(psnr(error.foregroundRmse), 12);
		expect(error.holes).toBe(0.5); // of the reference's 2 drawn pixels, 1 is black here
		expect(error.spill).toBe(0.5); // 1 pixel drawn where the reference is black, per reference pixel
	});

	it('image error: PSNR from the RMSE, and SSIM: 1 for equal frames, the closed form for a flat shift', () => {
		expect(psnr(255)).toBe(0);
		expect(psnr(2.55)).toBeCloseTo(40, 12);
		expect(psnr(0)).toBe(Infinity);
		const width = 16;
		const noise = new Uint8Array(width * 16 * 4).map((_, i) =>
			i % 4 === 3 ? 255 : (i * 37) % 256,
		);
		expect(ssim(noise, noise, width)).toBeCloseTo(1, 12);
		// Two flat grey frames, 100 and 120: variances 0, so SSIM = (2·100·120 + C1) / (100² + 120² + C1).
		const flat = (v) => new Uint8Array(width * 16 * 4).fill(v);
		const c1 = (0.01 * 255) ** 2;
		expect(ssim(flat(100), flat(120), width)).toBeCloseTo(
			(2 * 100 * 120 + c1) / (100 ** 2 + 120 ** 2 + c1),
			9,
		);
		// Noise against its inverse: structure anti-correlated, SSIM below 0.
		const inverse = noise.map((v, i) => (i % 4 === 3 ? 255 : 255 - v));
		expect(ssim(noise, inverse, width)).toBeLessThan(0);
		const error = createImageError(2, { width })
			.add(noise, noise)
			.add(flat(100), flat(120))
			.result();
		expect(error.ssim).toBeCloseTo((1 + ssim(flat(100), flat(120), width)) / 2, 12);
		expect(error.psnr).toBeCloseTo(psnr(error.rmse), 12);
	});

	it('image error over 4 × 4 blocks: a speckle moved within its blocks costs nothing there, and random frames match the block means computed apart', () => {
		const width = 12;
		const height = 8;
		const frame = (lit) => {
			const data = new Uint8Array(width * height * 4);
			for (let p = 0; p < width * height; p++) {
				const v = lit(p % width, Math.floor(p / width));
				data.set([v, v >> 1, 255 - v, 255], p * 4);
			}
			return data;
		};
		// Every other pixel lit, on the even columns, then on the odd ones: the same block means.
		const even = frame((x, y) => ((x + y) % 2 === 0 ? 200 : 0));
		const odd = frame((x, y) => ((x + y) % 2 === 1 ? 200 : 0));
		const speckle = createImageError(2, { width }).add(even, odd).result();
		expect(speckle.psnr).toBeLessThan(10);
		expect(speckle.blockRmse).toBe(0);
		expect(speckle.blockPsnr).toBe(Infinity);
		// Random frames: the blocks' means taken here as sums over each block's 16 pixels, then
		// compared; the partial row of blocks (rows 8–9 of a 10-row frame) is left out.
		let seed = 5;
		const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) % 256;
		const tall = (n) => new Uint8Array(width * 10 * 4).map((_, i) => (i % 4 === 3 ? 255 : n()));
		const a = tall(random);
		const b = tall(random);
		let squared = 0;
		for (let by = 0; by < 2; by++)
			for (let bx = 0; bx < 3; bx++)
				for (let c = 0; c < 3; c++) {
					let sa = 0;
					let sb = 0;
					for (let k = 0; k < 16; k++) {
						const i = ((by * 4 + (k >> 2)) * width + bx * 4 + (k & 3)) * 4 + c;
						sa += a[i];
						sb += b[i];
					}
					squared += ((sa - sb) / 16) ** 2;
				}
		const error = createImageError(2, { width }).add(a, b).result();
		expect(error.blockRmse).toBeCloseTo(Math.sqrt(squared / 18), 12);
		expect(error.blockPsnr).toBeCloseTo(psnr(error.blockRmse), 12);
		expect(createImageError().add(a, b).result().blockPsnr).toBeNaN(); // no width, no blocks
	});

	it('the Pareto front keeps the conditions nothing beats on time and error', () => {
		const front = paretoFront([
			{ time: 5, error: 9 },
			{ time: 6, error: 10 },
			{ time: 7, error: 3 },
			{ time: 8, error: 3 },
			{ time: 20, error: 0 },
			{ time: 4, error: NaN },
		]);
		expect(front.map((p) => p.time)).toEqual([5, 7, 20]);
	});

	it('baseline ratios pair frames at the same camera time', () => {
		// Two camera positions, the second 10× as expensive; every variant keeps its ratio.
		const base = [10, 100];
		const factors = [1, 1.04, 1.1, 1.2, 1.5, 1.8, 2.4];
		const frames = Object.fromEntries(
			VARIANTS.map((v, i) => [v.name, base.map((ms) => ms * factors[i])]),
		);
		const ratios = Object.fromEntries(
			featureRatios(frames).map((r) => [r.label.split(' (')[0].split(' /')[0], r.ratio]),
		);
		expect(ratios['PointProperties all off']).toBeCloseTo(1.04, 12);
		expect(ratios['round']).toBeCloseTo(1.2 / 1.1, 12);
		expect(ratios['texture']).toBeCloseTo(1.5 / 1.2, 12);
		expect(ratios['sphere lighting, 1 light']).toBeCloseTo(1.8 / 1.2, 12);
		// (2.4 − 1.8) / 3 lights = 0.2 of the unlit round 1.2 a light
		expect(ratios['each further directional light']).toBeCloseTo(1 + 0.2 / 1.2, 12);
		// A slow frame of one variant moves only its own pair's ratio.
		frames[VARIANTS[1].name][0] = 50;
		expect(featureRatios(frames)[0].ratio).toBeCloseTo((5 + 1.04) / 2, 12);
	});
});

describe('the models of a run', () => {
	it('leaves out factors with one level and fits the rest', () => {
		const samples = [];
		for (const points of [1000, 2000, 4000])
			for (const scale of [1, 10])
				for (let frame = 0; frame < 3; frame++)
					samples.push({
						points,
						scale,
						texture: 96,
						light: 1,
						wallMs: points / 100 + scale + frame,
					});
		const models = fitModels(samples);
		expect(models.constant).toEqual(['texSize', 'light']);
		expect(models.anovaTypeOne.rows.map((r) => r.term)).toEqual([
			'numPoint',
			'scale',
			'numPoint:scale',
		]);
		expect(models.normalization.numPoint).toEqual({ min: 1000, max: 4000 });
		expect(models.interactions.r2).toBeGreaterThan(0.5);
		expect(fitModels(samples.slice(0, 3)).skipped).toMatch(/too few/);
	});
});
