// Standalone SVG charts for the report: a grid of line (or scatter) panels with
// one shared legend, like the thesis's Figures 4.1–4.3. No dependencies; the
// files open in any browser.

/** Ten distinct colours (matplotlib's tab10, as the thesis's plots). */
export const PALETTE = [
	'#1f77b4',
	'#ff7f0e',
	'#2ca02c',
	'#d62728',
	'#9467bd',
	'#8c564b',
	'#e377c2',
	'#7f7f7f',
	'#bcbd22',
	'#17becf',
];

const escape = (text) =>
	String(text).replace(
		/[&<>"]/g,
		(c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c],
	);

const round = (value) => Math.round(value * 100) / 100;

/** About `count` round tick values covering [min, max] (1, 2, 5 × 10ⁿ steps). */
export function niceTicks(min, max, count = 5) {
	if (!(max > min)) {
		const pad = Math.abs(min) * 0.1 || 1;
		return niceTicks(min - pad, max + pad, count);
	}
	const rough = (max - min) / count;
	const power = 10 ** Math.floor(Math.log10(rough));
	const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= rough);
	const ticks = [];
	for (let value = Math.floor(min / step) * step; value <= max + step * 1e-9; value += step) {
		ticks.push(Number(value.toPrecision(12)));
	}
	if (ticks[ticks.length - 1] < max)
		ticks.push(Number((ticks[ticks.length - 1] + step).toPrecision(12)));
	return ticks;
}

/** A compact label: 1146222 → 1.15M, 20000 → 20k. */
export function shortNumber(value) {
	const abs = Math.abs(value);
	if (abs >= 1e6) return `${Number((value / 1e6).toPrecision(3))}M`;
	if (abs >= 1e4) return `${Number((value / 1e3).toPrecision(3))}k`;
	return String(Number(value.toPrecision(4)));
}

/**
 * @typedef {object} Series
 * @property {string} name
 * @property {string} color
 * @property {boolean} [dashed]
 * @property {boolean} [line]  false: markers only (scatter)
 * @property {[number, number][]} points  x is a value, or a category index
 *
 * @typedef {object} Panel
 * @property {string} title
 * @property {Series[]} series
 * @property {string[]} [categories]  x categories (then x values are indices)
 * @property {[number, number]} [yDomain]  shared y range
 * @property {string} [xLabel]  this panel's axis labels, when not the figure's
 * @property {string} [yLabel]
 */

function panel(p, { x0, y0, width, height, xLabel, yLabel }) {
	const margin = { left: 52, right: 12, top: 26, bottom: 40 };
	const plotW = width - margin.left - margin.right;
	const plotH = height - margin.top - margin.bottom;
	const xs = p.series.flatMap((s) => s.points.map(([x]) => x));
	const ys = p.series.flatMap((s) => s.points.map(([, y]) => y)).filter(Number.isFinite);
	const xTicks = p.categories
		? p.categories.map((_, i) => i)
		: niceTicks(Math.min(...xs), Math.max(...xs), 5);
	const yTicks = niceTicks(
		p.yDomain?.[0] ?? Math.min(0, ...ys),
		p.yDomain?.[1] ?? Math.max(...ys),
		5,
	);
	const [xMin, xMax] = p.categories
		? [-0.3, p.categories.length - 0.7]
		: [xTicks[0], xTicks[xTicks.length - 1]];
	const [yMin, yMax] = [yTicks[0], yTicks[yTicks.length - 1]];
	const sx = (x) => round(x0 + margin.left + ((x - xMin) / (xMax - xMin || 1)) * plotW);
	const sy = (y) => round(y0 + margin.top + plotH - ((y - yMin) / (yMax - yMin || 1)) * plotH);
	const parts = [
		`<text x="${x0 + margin.left + plotW / 2}" y="${y0 + 16}" text-anchor="middle" font-size="12" font-weight="bold">${escape(p.title)}</text>`,
		`<rect x="${x0 + margin.left}" y="${y0 + margin.top}" width="${plotW}" height="${plotH}" fill="none" stroke="#444"/>`,
	];
	for (const tick of yTicks) {
		parts.push(
			`<line x1="${x0 + margin.left}" x2="${x0 + margin.left + plotW}" y1="${sy(tick)}" y2="${sy(tick)}" stroke="#ddd"/>`,
			`<text x="${x0 + margin.left - 4}" y="${sy(tick) + 4}" text-anchor="end" font-size="10">${escape(shortNumber(tick))}</text>`,
		);
	}
	for (const tick of xTicks) {
		const label = p.categories ? p.categories[tick] : shortNumber(tick);
		parts.push(
			`<line x1="${sx(tick)}" x2="${sx(tick)}" y1="${y0 + margin.top + plotH}" y2="${y0 + margin.top + plotH + 4}" stroke="#444"/>`,
			`<text x="${sx(tick)}" y="${y0 + margin.top + plotH + 15}" text-anchor="middle" font-size="10">${escape(label)}</text>`,
		);
	}
	parts.push(
		`<text x="${x0 + margin.left + plotW / 2}" y="${y0 + height - 6}" text-anchor="middle" font-size="11">${escape(xLabel)}</text>`,
		`<text transform="translate(${x0 + 12} ${y0 + margin.top + plotH / 2}) rotate(-90)" text-anchor="middle" font-size="11">${escape(yLabel)}</text>`,
	);
	for (const series of p.series) {
		const points = series.points.filter(([, y]) => Number.isFinite(y));
		const coordinates = points.map(([x, y]) => `${sx(x)},${sy(y)}`);
		if (series.line !== false && coordinates.length > 1) {
			parts.push(
				`<polyline points="${coordinates.join(' ')}" fill="none" stroke="${series.color}" stroke-width="1.6"${series.dashed ? ' stroke-dasharray="5 3"' : ''}/>`,
			);
		}
		for (const [x, y] of points) {
			parts.push(
				`<circle cx="${sx(x)}" cy="${sy(y)}" r="${series.line === false ? 3 : 2.2}" fill="${series.dashed ? '#fff' : series.color}" stroke="${series.color}"/>`,
			);
		}
	}
	return parts.join('\n');
}

/**
 * A figure: panels in a grid and one legend for all of them.
 * @param {{ title: string, panels: Panel[], columns?: number, xLabel: string, yLabel: string,
 *   legend: Series[], note?: string, panelWidth?: number, panelHeight?: number }} figure
 * @returns {string} an SVG document
 */
export function chart({
	title,
	panels,
	columns = 2,
	xLabel,
	yLabel,
	legend,
	note,
	panelWidth = 380,
	panelHeight = 260,
}) {
	const rows = Math.ceil(panels.length / columns);
	const legendColumns = Math.max(1, Math.floor((columns * panelWidth) / 190));
	const legendRows = Math.ceil(legend.length / legendColumns);
	const top = 34;
	const width = columns * panelWidth;
	const legendTop = top + rows * panelHeight + 8;
	const height = legendTop + legendRows * 18 + (note ? 26 : 10);
	const parts = [
		`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="sans-serif">`,
		`<rect width="${width}" height="${height}" fill="#fff"/>`,
		`<text x="${width / 2}" y="22" text-anchor="middle" font-size="15" font-weight="bold">${escape(title)}</text>`,
	];
	panels.forEach((p, i) => {
		parts.push(
			panel(p, {
				x0: (i % columns) * panelWidth,
				y0: top + Math.floor(i / columns) * panelHeight,
				width: panelWidth,
				height: panelHeight,
				xLabel: p.xLabel ?? xLabel,
				yLabel: p.yLabel ?? yLabel,
			}),
		);
	});
	legend.forEach((series, i) => {
		const x = 20 + (i % legendColumns) * 190;
		const y = legendTop + Math.floor(i / legendColumns) * 18;
		parts.push(
			series.line === false
				? `<circle cx="${x + 12}" cy="${y + 5}" r="3" fill="${series.color}"/>`
				: `<line x1="${x}" x2="${x + 24}" y1="${y + 5}" y2="${y + 5}" stroke="${series.color}" stroke-width="2"${series.dashed ? ' stroke-dasharray="5 3"' : ''}/>`,
			`<text x="${x + 30}" y="${y + 9}" font-size="11">${escape(series.name)}</text>`,
		);
	});
	if (note) {
		parts.push(`<text x="10" y="${height - 8}" font-size="10" fill="#555">${escape(note)}</text>`);
	}
	parts.push('</svg>');
	return `${parts.join('\n')}\n`;
}
