// The report's figures: the thesis's Figures 4.1–4.3 (median FPS by one factor,
// a panel per level of another, a line per combination of the rest; dashed =
// light on) and the Pareto plot of image error against frame time.
import { paretoFront } from './analysis.js';
import { chart, PALETTE, shortNumber } from './svg.js';
import { textureName } from './sweep.js';

const lightName = (light) => (light ? 'light on' : 'light off');
const unique = (rows, field) => [...new Set(rows.map((r) => r[field]))].sort((a, b) => a - b);

/**
 * One figure of FPS against `x`, a panel per level of `panelBy`, a line per
 * (`colorBy`, light).
 */
function fpsFigure(
	rows,
	{ title, x, panelBy, colorBy, xLabel, panelTitle, colorName, categories },
) {
	const xs = unique(rows, x);
	const colors = unique(rows, colorBy);
	const lights = unique(rows, 'light');
	const lines = colors.flatMap((c, ci) =>
		lights.map((light) => ({
			name: `${colorName(c)}, ${lightName(light)}`,
			color: PALETTE[ci % PALETTE.length],
			dashed: light === 1,
			key: (row) => row[colorBy] === c && row.light === light,
		})),
	);
	const yMax = Math.max(...rows.map((r) => r.fps).filter(Number.isFinite));
	const panels = unique(rows, panelBy).map((level) => ({
		title: panelTitle(level),
		categories: categories ? xs.map(categories) : undefined,
		yDomain: [0, yMax],
		series: lines.map((line) => ({
			...line,
			points: rows
				.filter((r) => r[panelBy] === level && line.key(r))
				.sort((a, b) => a[x] - b[x])
				.map((r) => [categories ? xs.indexOf(r[x]) : r[x], r.fps]),
		})),
	}));
	return chart({
		title,
		panels,
		columns: Math.min(2, panels.length),
		xLabel,
		yLabel: 'median FPS',
		legend: lines,
		note: 'FPS = 1000 / median frame time (render + 1×1 readPixels), first frame of each block dropped',
	});
}

/**
 * @param {ReturnType<typeof import('./analysis.js').conditionSummaries>} rows
 * @param {ReturnType<typeof import('./budget.js').budgetSummary> | null} [budget]
 */
export function sweepFigures(rows, budget = null) {
	if (rows.length === 0)
		return budget ? { 'pareto-error-vs-time.svg': paretoFigure([], budget) } : {};
	return {
		'figure-4-1-fps-by-points.svg': fpsFigure(rows, {
			title: 'Figure 4.1: FPS by number of points (by texture size and light)',
			x: 'points',
			panelBy: 'scale',
			colorBy: 'texture',
			xLabel: 'number of points',
			panelTitle: (scale) => `scale = ${scale}`,
			colorName: (t) => `texture ${textureName(t)}`,
		}),
		'figure-4-2-fps-by-scale.svg': fpsFigure(rows, {
			title: 'Figure 4.2: FPS by point size scale (by texture size and light)',
			x: 'scale',
			panelBy: 'points',
			colorBy: 'texture',
			xLabel: 'pointSizeScaleFactor (= pointSizeMaxValue; min 1)',
			panelTitle: (points) => `${shortNumber(points)} points`,
			colorName: (t) => `texture ${textureName(t)}`,
		}),
		'figure-4-3-fps-by-texture.svg': fpsFigure(rows, {
			title: 'Figure 4.3: FPS by texture size (by scale and light)',
			x: 'texture',
			panelBy: 'points',
			colorBy: 'scale',
			xLabel: 'sprite texture (edge in px)',
			panelTitle: (points) => `${shortNumber(points)} points`,
			colorName: (s) => `scale ${s}`,
			categories: textureName,
		}),
		'pareto-error-vs-time.svg': paretoFigure(rows, budget),
	};
}

/** The budget sweep's panel: RMSE against median frame time, a line per density mode, the full draw alone. */
function budgetPanel(budget) {
	const line = (densitySize, name, color) => ({
		name,
		color,
		dashed: densitySize,
		points: budget.rows
			.filter((r) => r.densitySize === densitySize)
			.sort((a, b) => a.wall.median - b.wall.median)
			.map((r) => [r.wall.median, r.rmse]),
	});
	return {
		title: 'budget sweep: RMSE vs frame time, against the full draw',
		series: [
			line(false, 'budgets, fixed sizes', PALETTE[5 % PALETTE.length]),
			line(true, 'budgets, density sizes', PALETTE[6 % PALETTE.length]),
			{ name: 'full draw', color: '#000', line: false, points: [[budget.fullMedian, 0]] },
		],
	};
}

/** Image error against median frame time, a colour per point count, the front as a line. */
function paretoFigure(rows, budget = null) {
	const counts = unique(rows, 'points');
	const metric = (field, title) => {
		const points = rows.map((r) => ({ time: r.wall.median, error: r[field], row: r }));
		return {
			title,
			series: [
				...counts.map((count, i) => ({
					name: `${shortNumber(count)} points`,
					color: PALETTE[i % PALETTE.length],
					line: false,
					points: points.filter((p) => p.row.points === count).map((p) => [p.time, p.error]),
				})),
				{
					name: 'Pareto front',
					color: '#000',
					points: paretoFront(points).map((p) => [p.time, p.error]),
				},
			],
		};
	};
	const panels = rows.length
		? [
				metric('rmse', 'RMSE (sRGB, 0–255) vs frame time'),
				metric('differing', 'pixels differing by > 2/255 vs frame time'),
			]
		: [];
	if (budget) panels.push(budgetPanel(budget));
	return chart({
		title: 'Image error against run time: every condition vs its full-point-count reference',
		panels,
		columns: 2,
		xLabel: 'median frame time (ms)',
		yLabel: 'error',
		legend: panels.flatMap((panel, i) => (i === 1 && rows.length ? [] : panel.series)),
		note: 'reference: the same scale, texture and light at the largest point count, same camera times; lower-left is better',
	});
}
