// The budget sweep: a point octree of the grid's largest count (grown from the
// survey as the sweep grows it), streamed by X3DLoader under point budgets
// along the thesis's camera path, each frame timed and compared with the full
// draw (every point, one BinaryGeometry), with and without density-following
// sizes. Prints the targets of the streaming issue.
import { mkdir, rm, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { pack } from '@pointprops/x3d-pack';
import { dequantize, INT16_PRECISION, meanSpacing, resampleSurvey } from './cloud.js';
import { summarize } from './stats/descriptive.js';

/** Constant sizes (px) of the random-subset comparison. */
const RANDOM_SIZES = [1, 2, 3];

/** The thesis's largest grid count, and the budgets for it. */
export const FULL_BUDGET_POINTS = 11462229;
export const FULL_BUDGETS = Object.freeze([250000, 500000, 1000000, 2000000, 4000000]);

/** Budgets for another cloud size: the same fractions of the cloud. */
export function budgetsFor(points) {
	return FULL_BUDGETS.map((budget) => Math.round((budget * points) / FULL_BUDGET_POINTS));
}

/** Writes the plain full-draw buffers and the octree of `count` points; returns their names. */
export async function writeBudgetCloud(dir, survey, { count, seed }) {
	const spacing = meanSpacing(survey.box, survey.count);
	const jitter = [0, 1]
		.map((k) => ((spacing / 2) * INT16_PRECISION) / survey.box.size[k])
		.concat(0);
	const { codes, colors } = resampleSurvey(survey, count, { seed, jitter });
	await mkdir(dir, { recursive: true });
	await writeFile(join(dir, 'full-coord.bin'), codes);
	await writeFile(join(dir, 'full-color.bin'), colors);
	// x3d-pack's octree of the same decoded points, with its defaults (root spacing cube / 128,
	// leaves of up to 8192 points); the page draws it with the full draw's PointProperties.
	const output = join(dir, 'octree');
	await rm(output, { recursive: true, force: true });
	const started = performance.now();
	const packed = await pack(
		{ positions: dequantize(codes, survey.box), colors },
		{ output, name: 'octree' },
	);
	const packMs = performance.now() - started;
	return {
		coord: 'budget/full-coord.bin',
		color: 'budget/full-color.bin',
		octree: 'budget/octree/octree.x3d',
		nodes: packed.nodes,
		depth: packed.depth,
		packMs,
	};
}

/**
 * Runs the sweep in the page: the full draw first (the reference images and
 * frame times), then every budget × density size.
 */
export async function runBudgetSweep(call, files, survey, path, options, log) {
	const times = Array.from(
		{ length: options.budgetFrames },
		(_, i) => (path.cycleInterval * (i + 0.5)) / options.budgetFrames,
	);
	const setup = await call('budgetSetup', {
		coord: files.coord,
		color: files.color,
		octree: files.octree,
		box: survey.box,
		path,
		width: options.budgetWidth,
		height: options.budgetHeight,
		densityScale: options.densityScale,
		densityGrowth: options.densityGrowth,
		minNodePixels: options.minNodePixels,
	});
	log(
		`bench: budget sweep, ${options.budgetPoints} points, first frame ${setup.firstFrameMs.toFixed(0)} ms`,
	);
	const full = await call('budgetFull', {
		times,
		repeats: options.budgetRepeats,
		keepImage: options.images,
	});
	log(`bench: full draw: median ${median(full.wall).toFixed(0)} ms`);
	// What a uniform random subset of each budget's size gives at constant sizes (no octree).
	const random = await call('budgetRandom', {
		counts: options.budgets,
		sizes: RANDOM_SIZES,
		times,
	});
	for (const r of random)
		log(
			`bench: random subset ${r.count}, ${r.size} px: PSNR ${r.psnr.toFixed(1)} dB (foreground ${r.foregroundPsnr.toFixed(1)}, holes ${(r.holes * 100).toFixed(1)} %, spill ${(r.spill * 100).toFixed(1)} %)`,
		);
	const conditions = [];
	for (const densitySize of options.densitySizes ?? [false, true]) {
		for (const budget of [...options.budgets, Infinity]) {
			const measured = await call('budgetMeasure', {
				budget: Number.isFinite(budget) ? budget : 1e12,
				densitySize,
				times,
				repeats: options.budgetRepeats,
				keepImage: options.images,
			});
			conditions.push({ budget, densitySize, ...measured });
			log(
				`bench: budget ${Number.isFinite(budget) ? budget : 'all'}, density ${densitySize ? 'on' : 'off'}: median ${median(measured.wall).toFixed(0)} ms, PSNR ${measured.error.psnr.toFixed(1)} dB (4 × 4 blocks ${measured.error.blockPsnr.toFixed(1)} dB)`,
			);
		}
	}
	await call('budgetDispose');
	return {
		points: options.budgetPoints,
		budgets: options.budgets,
		width: options.budgetWidth,
		height: options.budgetHeight,
		densityScale: options.densityScale,
		densityGrowth: setup.densityGrowth,
		minNodePixels: options.minNodePixels,
		times,
		setup,
		full,
		random,
		conditions,
		nodes: files.nodes,
		packMs: files.packMs,
	};
}

const median = (values) => summarize(values).median;

/** Rows of the report, and the targets checked on them (ratios within this run). */
export function budgetSummary(sweep) {
	const fullMedian = median(sweep.full.wall);
	const rows = sweep.conditions.map((c) => {
		const wall = summarize(c.wall);
		return {
			budget: c.budget,
			densitySize: c.densitySize,
			wall,
			ratio: wall.median / fullMedian,
			shown: summarize(c.shown).median,
			gpuBytes: Math.max(...c.gpuBytes),
			...c.error,
		};
	});
	const at = (budget, density) =>
		rows.find((r) => r.budget === budget && r.densitySize === density);
	const [quarter, , million] = sweep.budgets ?? [];
	const targets = [];
	const one = at(million, true);
	if (one)
		targets.push({
			name: `budget ${million.toLocaleString('en-US')}, density sizes: median frame ≤ 0.15 × full draw, PSNR ≥ 30 dB`,
			value: `${one.ratio.toFixed(3)} ×, ${one.psnr.toFixed(1)} dB`,
			met: one.ratio <= 0.15 && one.psnr >= 30,
		});
	targets.push({
		name: 'first frame ≤ 1 s after the load starts',
		value: `${sweep.setup.firstFrameMs.toFixed(0)} ms`,
		met: sweep.setup.firstFrameMs <= 1000,
	});
	const low = at(quarter, true);
	if (low)
		targets.push({
			name: `budget ${quarter.toLocaleString('en-US')}, density sizes: PSNR ≥ 25 dB`,
			value: `${low.psnr.toFixed(1)} dB`,
			met: low.psnr >= 25,
		});
	return { fullMedian, rows, targets };
}
