// Writes a run's report folder: report.md (also the summary printed on stdout),
// run.json (everything measured), CSVs of frames, conditions and baselines, the
// SVG figures, and optionally the reference frames as PNG.
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { baselineSummaries, conditionSummaries, fitModels, paretoFront } from './analysis.js';
import { encodePNG } from './png.js';
import { textureName } from './sweep.js';
import { summarize } from './stats/descriptive.js';
import { sweepFigures } from './plots.js';
import { peersFiles, peersSection } from './peers/report.js';
import { csv, fixed, scientific, table } from './tables.js';
import { budgetSummary } from './budget.js';

/** Writes everything into `out`; returns the markdown summary. */
export async function writeReport(out, run) {
	await mkdir(out, { recursive: true });
	const sections = [`# pointprops bench, ${run.started}`, `Command: \`${run.command}\``];
	sections.push(environmentSection(run));
	// Frames saved as PNG stay out of the JSON.
	const files = {
		'run.json': JSON.stringify(run, (key, value) => (key === 'image' ? undefined : value), 1),
	};
	const budget = run.budget ? budgetSummary(run.budget) : null;
	if (run.sweep) {
		const rows = conditionSummaries(run.sweep);
		const models = fitModels(run.sweep.samples);
		sections.push(
			loaderSection(run.sweep),
			conditionsSection(rows, run.sweep.samples),
			modelSection(models),
		);
		sections.push(paretoSection(rows));
		Object.assign(files, sweepFigures(rows, budget));
		files['frames.csv'] = framesCSV(run.sweep.samples);
		files['conditions.csv'] = conditionsCSV(rows);
		if (!models.skipped) files['anova.csv'] = anovaCSV(models);
		for (const condition of run.sweep.conditions) {
			const image = condition.error?.image;
			if (image) {
				files[
					`frame-${condition.points}-s${condition.scale}-t${condition.texture}-l${condition.light}.png`
				] = encodePNG(image.width, image.height, Buffer.from(image.data, 'base64'));
			}
		}
	}
	if (budget) {
		sections.push(budgetSection(budget, run.budget));
		files['budget.csv'] = budgetCSV(budget);
		const png = (image) => encodePNG(image.width, image.height, Buffer.from(image.data, 'base64'));
		if (run.budget.full.image) files['budget-full.png'] = png(run.budget.full.image);
		for (const c of run.budget.conditions)
			if (c.image)
				files[
					`budget-${Number.isFinite(c.budget) ? c.budget : 'none'}-density-${c.densitySize ? 'on' : 'off'}.png`
				] = png(c.image);
		if (!run.sweep) Object.assign(files, sweepFigures([], budget));
	}
	if (run.baselines) {
		const summaries = baselineSummaries(run.baselines);
		sections.push(baselineSection(summaries, run.baselines));
		files['baselines.csv'] = baselinesCSV(summaries);
	}
	if (run.peers) {
		sections.push(peersSection(run.peers));
		Object.assign(files, peersFiles(run.peers, { images: run.options.images }));
	}
	const pageErrors = [...(run.pageErrors ?? []), ...(run.peers?.pageErrors ?? [])];
	if (pageErrors.length) {
		sections.push(
			`## Page messages\n\n${pageErrors
				.slice(0, 20)
				.map((e) => `- ${e}`)
				.join('\n')}`,
		);
	}
	sections.push(
		`## Files\n\n${Object.keys(files)
			.sort()
			.map((f) => `- ${f}`)
			.join('\n')}`,
	);
	const markdown = `${sections.join('\n\n')}\n`;
	files['report.md'] = markdown;
	for (const [name, content] of Object.entries(files)) await writeFile(join(out, name), content);
	return markdown;
}

function environmentSection({ environment: e, options: o, survey, started, finished }) {
	const lines = [
		`- Chromium: ${e.chromium} (${e.executablePath})`,
		`- WebGL: ${e.renderer}; ${e.version}; ${e.shadingLanguage}`,
		`- ALIASED_POINT_SIZE_RANGE: [${e.aliasedPointSizeRange.join(', ')}]; MAX_TEXTURE_SIZE ${e.maxTextureSize}; EXT_disjoint_timer_query_webgl2: ${e.timerQuery ? 'yes' : 'no'}`,
		`- CPU: ${e.cpus} × ${e.cpuModel} (navigator.hardwareConcurrency ${e.hardwareConcurrency}); load average at start ${e.loadAverage.map((l) => l.toFixed(2)).join(' ')}`,
		`- ${e.platform}; Node ${e.node}; three.js r${e.three}; commit ${e.commit}`,
		`- Canvas ${o.width}×${o.height} CSS px at devicePixelRatio ${e.devicePixelRatio}; ${o.rounds} round(s) × ${o.frames} frames per condition over a ${o.duration} s path; ${o.errorFrames} frame(s) compared per condition`,
		`- PointProperties: pointSizeMinValue 1, pointSizeMaxValue = pointSizeScaleFactor = scale, attenuation ${o.attenuation.join(' ')}; round splats; light on = sphere lighting with one DirectionalLight`,
		`- Survey: ${survey.count} points from ${survey.file} (× ${survey.metresPerUnit.toPrecision(7)} m per unit), box ${survey.box.size.map((s) => s.toFixed(1)).join(' × ')} m`,
		`- Run: ${started} → ${finished}`,
	];
	return `## Environment\n\n${lines.join('\n')}\n\nTimes are wall-clock ms of render + a 1×1 readPixels (which waits for the frame), with the GPU time of EXT_disjoint_timer_query_webgl2 next to them. On a software rasterizer shared with other work they are noisy: compare ratios within one run, not absolute numbers across machines.`;
}

function loaderSection(sweep) {
	const warnings = [...new Set(sweep.loads.flatMap((l) => l.warnings))];
	return `## Scenes\n\nX3DLoader built all ${sweep.loads.length} scenes: BinaryGeometry points with PointPropertiesMaterial, ImageTexture, Viewpoint, the TimeSensor → interpolator → ROUTE animation (checked against the path), DirectionalLight.${
		warnings.length
			? `\n\nLoader warnings:\n${warnings
					.slice(0, 20)
					.map((w) => `- ${w}`)
					.join('\n')}`
			: ' No loader warnings.'
	}`;
}

function conditionsSection(rows, samples) {
	const agreement = summarize(
		samples.filter((s) => s.gpuMs != null).map((s) => s.gpuMs / s.wallMs),
	);
	const body = rows.map((r) => [
		r.points,
		r.scale,
		textureName(r.texture),
		r.light ? 'on' : 'off',
		r.wall.n,
		fixed(r.wall.median),
		fixed(r.wall.p10),
		fixed(r.wall.p90),
		fixed(r.fps, 1),
		fixed(r.gpu.median),
		fixed(r.rmse),
		fixed(r.differing * 100, 1),
	]);
	return `## Frame times per condition\n\n${table(
		[
			'points',
			'scale',
			'texture',
			'light',
			'frames',
			'median ms',
			'p10 ms',
			'p90 ms',
			'FPS',
			'GPU ms (timer query)',
			'RMSE',
			'% px > 2/255',
		],
		body,
	)}\n\nRMSE and % px: against the same scale, texture and light at the largest point count (${Math.max(...rows.map((r) => r.points))}), at the same camera times.\n\nCross-check: timer-query GPU time / wall time per frame, median ${fixed(agreement.median, 3)} (p10 ${fixed(agreement.p10, 3)}, p90 ${fixed(agreement.p90, 3)}, ${agreement.n} frames).`;
}

function olsTable(fit) {
	return table(
		['term', 'coefficient', 'std err', 't', 'P>|t|'],
		fit.terms.map((t) => [
			t.name,
			fixed(t.coefficient, 4),
			fixed(t.standardError, 4),
			fixed(t.t, 2),
			scientific(t.p),
		]),
	);
}

function olsSummary(fit) {
	return table(
		['R²', 'adj. R²', 'F', 'p(F)', 'cond. no.', 'Durbin–Watson', 'Jarque–Bera', 'Prob(JB)', 'n'],
		[
			[
				fixed(fit.r2, 3),
				fixed(fit.adjustedR2, 3),
				fixed(fit.fStatistic, 1),
				scientific(fit.fPValue),
				fixed(fit.conditionNumber, 1),
				fixed(fit.durbinWatson, 3),
				fixed(fit.jarqueBera, 2),
				scientific(fit.jarqueBeraPValue),
				fit.n,
			],
		],
	);
}

function anovaTable(result) {
	return table(
		['term', 'sum_sq', 'df', 'F', 'PR(>F)'],
		[
			...result.rows.map((r) => [r.term, fixed(r.sumSq, 6), r.df, fixed(r.F, 3), scientific(r.p)]),
			['Residual', fixed(result.residual.sumSq, 6), result.residual.df, '', ''],
		],
	);
}

function modelSection(models) {
	const ranges = Object.entries(models.normalization)
		.map(([name, { min, max }]) => `${name} ${fixed(min, 2)}…${fixed(max, 2)}`)
		.join(', ');
	const head = `## Statistics (thesis chapter 4)\n\nEvery frame is one sample (FPS = 1000 / frame ms). Factors and FPS are min–max normalised to [0, 1] as in the thesis (ranges: ${ranges}; texSize is the sprite's edge, 0 = none).${models.constant.length ? ` Left out, one level only: ${models.constant.join(', ')}.` : ''}`;
	if (models.skipped) return `${head}\n\nNot fitted: ${models.skipped}.`;
	return [
		head,
		`### OLS, main effects: fps ~ ${models.mainEffects.terms
			.slice(1)
			.map((t) => t.name)
			.join(' + ')}`,
		olsSummary(models.mainEffects),
		olsTable(models.mainEffects),
		'### OLS with all interactions (the model the ANOVA tests; Table 4.1 summarises this one)',
		olsSummary(models.interactions),
		olsTable(models.interactions),
		'### Multi-way ANOVA, Type I (sequential, statsmodels anova_lm default; the thesis’s Table 4.2, whose sums of squares add up to the total)',
		anovaTable(models.anovaTypeOne),
		'### Multi-way ANOVA, Type II (each term given all terms not containing it; anova_lm typ=2)',
		anovaTable(models.anovaTypeTwo),
		'Thesis (Iris 6100, 220,721 samples): R² 0.853, every main effect and two-way interaction significant, scale:texSize:light (p 0.081) and the four-way term (p 0.25) not.',
	].join('\n\n');
}

function paretoSection(rows) {
	const points = rows.map((r) => ({ time: r.wall.median, error: r.rmse, row: r }));
	const front = paretoFront(points);
	if (!front.length)
		return '## Error against run time\n\nNo image error measured (--error-frames 0).';
	const body = front.map(({ row: r }) => [
		r.points,
		r.scale,
		textureName(r.texture),
		r.light ? 'on' : 'off',
		fixed(r.wall.median),
		fixed(r.rmse),
		fixed(r.differing * 100, 1),
	]);
	return `## Error against run time\n\nThe conditions no other beats on both median frame time and RMSE (pareto-error-vs-time.svg plots all):\n\n${table(
		['points', 'scale', 'texture', 'light', 'median ms', 'RMSE', '% px > 2/255'],
		body,
	)}`;
}

const budgetName = (budget) => (Number.isFinite(budget) ? budget.toLocaleString('en-US') : 'none');

function budgetSection(summary, sweep) {
	const body = summary.rows.map((r) => [
		budgetName(r.budget),
		r.densitySize ? 'on' : 'off',
		r.wall.n,
		fixed(r.wall.median),
		fixed(r.ratio, 3),
		Math.round(r.shown).toLocaleString('en-US'),
		fixed(r.gpuBytes / 2 ** 20, 1),
		fixed(r.rmse),
		fixed(r.psnr, 1),
		fixed(r.blockPsnr, 1),
		fixed(r.ssim, 3),
		fixed(r.differing * 100, 1),
		fixed(r.foregroundPsnr, 1),
		fixed(r.holes * 100, 1),
		fixed(r.spill * 100, 1),
	]);
	const noise = sweep.full.noise;
	const noiseLine = noise
		? `Noise floor (the full draw of the same points in another order, against the full draw): RMSE ${fixed(noise.rmse)}, PSNR ${fixed(noise.psnr, 1)} dB (4 × 4 blocks ${fixed(noise.blockPsnr, 1)} dB), SSIM ${fixed(noise.ssim, 3)}, foreground PSNR ${fixed(noise.foregroundPsnr, 1)} dB, holes ${fixed(noise.holes * 100, 1)} %, spill ${fixed(noise.spill * 100, 1)} %.`
		: '';
	const randomRows = (sweep.random ?? []).map((r) => [
		r.count.toLocaleString('en-US'),
		r.size,
		fixed(r.psnr, 1),
		fixed(r.blockPsnr, 1),
		fixed(r.ssim, 3),
		fixed(r.foregroundPsnr, 1),
		fixed(r.holes * 100, 1),
		fixed(r.spill * 100, 1),
	]);
	const randomSection = randomRows.length
		? `\n\nFor comparison, a uniform random subset of the same points (the first of the shuffled order, no octree) at constant sizes, against the full draw:\n\n${table(['points', 'size px', 'PSNR dB', 'PSNR dB, 4 × 4 blocks', 'SSIM', 'foreground PSNR dB', '% holes', '% spill'], randomRows)}`
		: '';
	const targets = summary.targets.map((t) => `- ${t.met ? '✅' : '❌'} ${t.name}: ${t.value}`);
	return `## Point budget (streaming octree, ${sweep.points.toLocaleString('en-US')} points, ${sweep.width}×${sweep.height})

X3DLoader streams an x3d-pack octree (${sweep.nodes} nodes, written in ${(sweep.packMs / 1000).toFixed(1)} s) of the same points the full draw draws as one buffer, along the thesis's camera path at ${sweep.times.length} times. A frame is cloud.update + render + 1×1 readPixels, after the nodes the view wants are in and uploaded (the full draw: render + readPixels). Error against the full draw at the same times: RMSE and PSNR over the sRGB channels, SSIM on the luma (8×8 windows). PointProperties 1 px (min 1, max 1, attenuation 1 0 0.01), square splats; density sizes: each splat at most ${sweep.densityScale} spacings of the finest level drawn there and at most 1 + ${sweep.densityGrowth ?? 1} · (growth − 1) times PointProperties' size (growth: how much sparser the drawn points are there than the whole cloud's), never below PointProperties' size. Nodes projecting below ${sweep.minNodePixels} px are not drawn; budget none: every node that allows.

Full draw: median ${fixed(summary.fullMedian)} ms (${sweep.full.wall.length} frames). First frame (load start → the root drawn): ${fixed(sweep.setup.firstFrameMs, 0)} ms.

${noiseLine}

${table(['budget', 'density sizes', 'frames', 'median ms', '× full draw', 'points shown', 'GPU MiB', 'RMSE', 'PSNR dB', 'PSNR dB, 4 × 4 blocks', 'SSIM', '% px > 2/255', 'foreground PSNR dB', '% holes', '% spill'], body)}

PSNR over 4 × 4 blocks: of the frames' block means, the frames at a quarter of their resolution (about the thesis's 320×200 canvas); the full draw's 1 px points light a speckle of pixels that no other set of points reproduces, which the full-resolution PSNR mostly measures, and which the block means average out. Foreground: the pixels either frame draws (the black sky left out). Holes: pixels of the full draw this frame leaves black; spill: pixels this frame draws where the full draw is black; both per pixel of the full draw.${randomSection}

Targets (ratios within this run):

${targets.join('\n')}`;
}

function budgetCSV(summary) {
	return csv(
		[
			'budget',
			'densitySize',
			'frames',
			'medianMs',
			'ratioToFull',
			'shown',
			'gpuBytes',
			'rmse',
			'psnr',
			'blockPsnr',
			'ssim',
			'differing',
			'foregroundPsnr',
			'holes',
			'spill',
		],
		summary.rows.map((r) => [
			Number.isFinite(r.budget) ? r.budget : 'none',
			r.densitySize,
			r.wall.n,
			r.wall.median,
			r.ratio,
			r.shown,
			r.gpuBytes,
			r.rmse,
			r.psnr,
			r.blockPsnr,
			r.ssim,
			r.differing,
			r.foregroundPsnr,
			r.holes,
			r.spill,
		]),
	);
}

function baselineSection(summaries, baselines) {
	const parts = [
		`## Baselines (${baselines.points} points, constant size, same camera path)\n\nPointPropertiesMaterial with min = max = size and attenuation 1 0 0 draws every point at \`size\` px, as PointsMaterial with sizeAttenuation false. RMSE / % px compare each variant's frames with PointsMaterial's.`,
	];
	for (const { size, rows, ratios, gpuRatios } of summaries) {
		parts.push(
			`### ${size} px`,
			table(
				[
					'variant',
					'median ms',
					'p10',
					'p90',
					'GPU ms',
					'× PointsMaterial',
					'RMSE',
					'% px > 2/255',
				],
				rows.map((r) => [
					r.variant,
					fixed(r.wall.median),
					fixed(r.wall.p10),
					fixed(r.wall.p90),
					fixed(r.gpu.median),
					fixed(r.ratio, 3),
					fixed(r.rmse),
					fixed(r.differing * 100, 1),
				]),
			),
			table(
				['ratio', 'wall', 'GPU', 'note'],
				ratios.map((r, i) => [
					r.label,
					fixed(r.ratio, 3),
					fixed(gpuRatios[i].ratio, 3),
					r.note ?? '',
				]),
			),
		);
	}
	return parts.join('\n\n');
}

function framesCSV(samples) {
	return csv(
		['points', 'scale', 'texture', 'light', 'round', 'frame', 'time_s', 'wall_ms', 'gpu_ms', 'fps'],
		samples.map((s) => [
			s.points,
			s.scale,
			s.texture,
			s.light,
			s.round,
			s.frame,
			s.time,
			s.wallMs.toFixed(3),
			s.gpuMs?.toFixed(3),
			(1000 / s.wallMs).toFixed(3),
		]),
	);
}

function conditionsCSV(rows) {
	return csv(
		[
			'points',
			'scale',
			'texture',
			'light',
			'frames',
			'median_ms',
			'p10_ms',
			'p90_ms',
			'fps',
			'gpu_median_ms',
			'rmse',
			'differing',
		],
		rows.map((r) => [
			r.points,
			r.scale,
			r.texture,
			r.light,
			r.wall.n,
			r.wall.median.toFixed(3),
			r.wall.p10.toFixed(3),
			r.wall.p90.toFixed(3),
			r.fps.toFixed(3),
			fixed(r.gpu.median, 3),
			fixed(r.rmse, 4),
			fixed(r.differing, 5),
		]),
	);
}

function anovaCSV(models) {
	const rows = [];
	for (const result of [models.anovaTypeOne, models.anovaTypeTwo]) {
		for (const r of result.rows) rows.push([result.type, r.term, r.sumSq, r.df, r.F, r.p]);
		rows.push([result.type, 'Residual', result.residual.sumSq, result.residual.df, '', '']);
	}
	return csv(['type', 'term', 'sum_sq', 'df', 'F', 'p'], rows);
}

function baselinesCSV(summaries) {
	return csv(
		[
			'size',
			'variant',
			'median_ms',
			'p10_ms',
			'p90_ms',
			'gpu_median_ms',
			'ratio',
			'rmse',
			'differing',
		],
		summaries.flatMap(({ size, rows }) =>
			rows.map((r) => [
				size,
				`"${r.variant}"`,
				r.wall.median.toFixed(3),
				r.wall.p10.toFixed(3),
				r.wall.p90.toFixed(3),
				fixed(r.gpu.median, 3),
				r.ratio.toFixed(4),
				fixed(r.rmse, 4),
				fixed(r.differing, 5),
			]),
		),
	);
}
