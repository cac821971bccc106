// How the report writes numbers, markdown tables and CSV rows (report.js and
// peers/report.js).

/** A number with `digits` decimals, '–' when not finite. */
export const fixed = (value, digits = 2) => (Number.isFinite(value) ? value.toFixed(digits) : '–');

export const scientific = (value) =>
	Number.isFinite(value) ? (value === 0 ? '0' : value.toExponential(3)) : '–';

export const table = (head, rows) =>
	[
		`| ${head.join(' | ')} |`,
		`| ${head.map(() => '---').join(' | ')} |`,
		...rows.map((row) => `| ${row.join(' | ')} |`),
	].join('\n');

export const csv = (head, rows) =>
	`${[head, ...rows].map((row) => row.map((v) => (v == null ? '' : String(v))).join(',')).join('\n')}\n`;
