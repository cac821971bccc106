// The bench's statistics against answers derived independently: closed forms of
// the F distribution, the p values printed in the thesis's Table 4.2, textbook
// ANOVA formulas on a balanced design, Cramer's rule on an unbalanced one, and
// (for the whole OLS summary and both ANOVA types) numbers from statsmodels.
import { describe, expect, it } from 'vitest';
import {
	chiSquare2Survival,
	fSurvival,
	logGamma,
	regularizedBeta,
	tTwoSided,
} from '../../apps/bench/src/stats/distributions.js';
import {
	median,
	minMaxNormalize,
	quantileSorted,
	summarize,
} from '../../apps/bench/src/stats/descriptive.js';
import {
	anova,
	factorialDesign,
	factorialTerms,
	fitOLS,
	symmetricEigenvalues,
} from '../../apps/bench/src/stats/linear-model.js';

const relative = (actual, expected) => Math.abs(actual - expected) / Math.abs(expected);

describe('distributions', () => {
	it('logGamma matches factorials and Γ(1/2) = √π', () => {
		expect(logGamma(1)).toBeCloseTo(0, 14);
		expect(logGamma(5)).toBeCloseTo(Math.log(24), 13);
		expect(logGamma(21)).toBeCloseTo(Math.log(2432902008176640000), 11);
		expect(logGamma(0.5)).toBeCloseTo(0.5 * Math.log(Math.PI), 13);
		expect(logGamma(0.1)).toBeCloseTo(Math.log(9.513507698668732), 12);
	});

	it('regularizedBeta has I_x(1, b) = 1 − (1 − x)^b and the symmetry I_x(a, b) = 1 − I_1−x(b, a)', () => {
		for (const [x, b] of [
			[0.3, 2.5],
			[0.9, 0.5],
			[0.01, 40],
		]) {
			expect(regularizedBeta(x, 1, b)).toBeCloseTo(1 - (1 - x) ** b, 13);
		}
		expect(regularizedBeta(0.37, 3.2, 7.9) + regularizedBeta(0.63, 7.9, 3.2)).toBeCloseTo(1, 13);
		// I_x(a, 1) = x^a
		expect(regularizedBeta(0.42, 4.5, 1)).toBeCloseTo(0.42 ** 4.5, 14);
	});

	it('fSurvival matches the closed forms for d1 = 2, d2 = 2 and d1 = d2 = 1', () => {
		for (const [f, d2] of [
			[0.5, 3],
			[4.2, 17],
			[30, 120],
		]) {
			// d1 = 2: P(F > f) = (1 + 2f/d2)^(−d2/2)
			expect(relative(fSurvival(f, 2, d2), (1 + (2 * f) / d2) ** (-d2 / 2))).toBeLessThan(1e-12);
		}
		for (const [f, d1] of [
			[0.7, 3],
			[9, 6],
		]) {
			// d2 = 2: P(F > f) = 1 − (d1 f / (2 + d1 f))^(d1/2)
			const expected = 1 - ((d1 * f) / (2 + d1 * f)) ** (d1 / 2);
			expect(relative(fSurvival(f, d1, 2), expected)).toBeLessThan(1e-12);
		}
		// d1 = d2 = 1: P(F > f) = 1 − (2/π) atan √f
		expect(fSurvival(3, 1, 1)).toBeCloseTo(1 - (2 / Math.PI) * Math.atan(Math.sqrt(3)), 13);
		expect(fSurvival(0, 3, 4)).toBe(1);
		expect(fSurvival(Infinity, 3, 4)).toBe(0);
	});

	it('fSurvival gives the 5 % points of printed F tables', () => {
		expect(fSurvival(4.9646, 1, 10)).toBeCloseTo(0.05, 4);
		expect(fSurvival(3.8853, 2, 12)).toBeCloseTo(0.05, 4);
		expect(fSurvival(2.4495, 5, 40)).toBeCloseTo(0.05, 4);
	});

	it('fSurvival reproduces the p values of the thesis’s Table 4.2 (df 1 and 220,705)', () => {
		const table = [
			[1.325399, 2.496267e-1],
			[3.043052, 8.108473e-2],
			[5.694379, 1.702017e-2],
			[49.007106, 2.557597e-12],
			[54.090297, 1.921434e-13],
			[538.724645, 4.965394e-119],
			[662.46628, 7.146492e-146],
			[701.03333, 3.111288e-154],
		];
		for (const [F, p] of table) expect(relative(fSurvival(F, 1, 220705), p)).toBeLessThan(1e-5);
		expect(fSurvival(965425.624661, 1, 220705)).toBe(0);
	});

	it('tTwoSided and chiSquare2Survival', () => {
		// t with 1 df is Cauchy: P(|T| > t) = 1 − (2/π) atan t
		expect(tTwoSided(2, 1)).toBeCloseTo(1 - (2 / Math.PI) * Math.atan(2), 13);
		expect(tTwoSided(-2, 1)).toBeCloseTo(tTwoSided(2, 1), 15);
		expect(tTwoSided(2.228, 10)).toBeCloseTo(0.05, 3); // printed t tables
		expect(chiSquare2Survival(5.991)).toBeCloseTo(0.05, 4);
	});
});

describe('descriptive statistics', () => {
	it('interpolates quantiles between order statistics (type 7)', () => {
		const sorted = [1, 2, 4, 8, 16];
		expect(quantileSorted(sorted, 0.5)).toBe(4);
		expect(quantileSorted(sorted, 0.1)).toBeCloseTo(1.4, 14); // position 0.4
		expect(quantileSorted(sorted, 0.9)).toBeCloseTo(12.8, 14); // position 3.6: 8 + 0.6 · 8
		expect(median([3, 1, 2, 10])).toBe(2.5);
		const s = summarize([5, 1, 3]);
		expect([s.n, s.median, s.mean, s.min, s.max]).toEqual([3, 3, 3, 1, 5]);
		expect(summarize([]).median).toBeNaN();
	});

	it('min–max normalises to [0, 1] and maps constants to 0', () => {
		const { values, min, max } = minMaxNormalize([20000, 50000, 100000]);
		expect(Array.from(values)).toEqual([0, 0.375, 1]);
		expect([min, max]).toEqual([20000, 100000]);
		expect(Array.from(minMaxNormalize([7, 7]).values)).toEqual([0, 0]);
	});
});

describe('OLS', () => {
	it('a straight line matches the closed forms of simple regression', () => {
		const x = [0, 1, 2, 3, 4, 5];
		const y = [1.1, 2.9, 5.2, 7.1, 8.8, 11.2];
		const n = x.length;
		const mean = (v) => v.reduce((a, b) => a + b, 0) / v.length;
		const mx = mean(x);
		const my = mean(y);
		let sxx = 0;
		let sxy = 0;
		let syy = 0;
		for (let i = 0; i < n; i++) {
			sxx += (x[i] - mx) ** 2;
			sxy += (x[i] - mx) * (y[i] - my);
			syy += (y[i] - my) ** 2;
		}
		const slope = sxy / sxx;
		const rss = syy - slope * sxy;
		const fit = fitOLS(
			[Float64Array.from(x, () => 1), Float64Array.from(x)],
			['Intercept', 'x'],
			y,
		);
		expect(fit.coefficients[1]).toBeCloseTo(slope, 12);
		expect(fit.coefficients[0]).toBeCloseTo(my - slope * mx, 12);
		expect(fit.r2).toBeCloseTo((sxy * sxy) / (sxx * syy), 12);
		expect(fit.rss).toBeCloseTo(rss, 12);
		expect(fit.terms[1].standardError).toBeCloseTo(Math.sqrt(rss / (n - 2) / sxx), 12);
		expect(fit.fStatistic).toBeCloseTo((slope * sxy) / (rss / (n - 2)), 8);
	});

	it('refuses a collinear design with a message naming the column', () => {
		const ones = new Float64Array(5).fill(1);
		expect(() => fitOLS([ones, ones], ['Intercept', 'light'], [1, 2, 3, 4, 5])).toThrow(/light/);
	});

	it('Jacobi eigenvalues of a symmetric matrix', () => {
		// [[2, 1], [1, 2]] has eigenvalues 1 and 3.
		const values = symmetricEigenvalues([2, 1, 1, 2], 2).sort((a, b) => a - b);
		expect(values[0]).toBeCloseTo(1, 14);
		expect(values[1]).toBeCloseTo(3, 14);
	});

	it('matches statsmodels’ OLS summary on a three-factor dataset', () => {
		const { factors, y } = threeFactorData();
		const { columns, names } = factorialDesign(factors);
		const fit = fitOLS(columns, names, y);
		// statsmodels 0.15.0: smf.ols('y ~ (a+b+c)**3', df).fit() (see threeFactorData).
		const params = [
			1.18623331925369, 1.3880546064570747, -1.4084369941235444, -0.113614122237498,
			1.7235285814112948, 1.4849404568079871, 0.3602919417177486, -1.0837716191602866,
		];
		const bse = [
			0.13364685502798127, 0.3190774930883726, 0.23907476225730054, 0.2902921897618346,
			0.5071541568080966, 0.4622237577569417, 0.49619921163158964, 0.7661303890887867,
		];
		expect(names).toEqual(['Intercept', 'a', 'b', 'c', 'a:b', 'a:c', 'b:c', 'a:b:c']);
		params.forEach((value, j) => expect(fit.coefficients[j]).toBeCloseTo(value, 11));
		bse.forEach((value, j) => expect(fit.terms[j].standardError).toBeCloseTo(value, 11));
		expect(fit.r2).toBeCloseTo(0.9777455883183782, 12);
		expect(fit.adjustedR2).toBeCloseTo(0.9680092832076687, 12);
		expect(relative(fit.fStatistic, 100.42265286478117)).toBeLessThan(1e-10);
		expect(relative(fit.fPValue, 5.082405125979482e-12)).toBeLessThan(1e-8);
		expect(fit.conditionNumber).toBeCloseTo(35.950827266005064, 9);
		expect(fit.durbinWatson).toBeCloseTo(1.4109804513641613, 12);
		expect(fit.jarqueBera).toBeCloseTo(1.718786930396031, 10);
		expect(fit.jarqueBeraPValue).toBeCloseTo(0.42341882270067255, 10);
		expect(fit.skew).toBeCloseTo(-0.37606003192770565, 10);
		expect(fit.kurtosis).toBeCloseTo(1.9261739712867065, 10);
	});
});

describe('ANOVA', () => {
	it('orders terms like the thesis’s Table 4.2: main effects, then two-, three-, four-way', () => {
		const names = factorialTerms(['numPoint', 'scale', 'texSize', 'light']).map((t) => t.name);
		expect(names).toEqual([
			'numPoint',
			'scale',
			'texSize',
			'light',
			'numPoint:scale',
			'numPoint:texSize',
			'numPoint:light',
			'scale:texSize',
			'scale:light',
			'texSize:light',
			'numPoint:scale:texSize',
			'numPoint:scale:light',
			'numPoint:texSize:light',
			'scale:texSize:light',
			'numPoint:scale:texSize:light',
		]);
	});

	it('a balanced 2×2 design gives the textbook sums of squares in both types', () => {
		// Cells (a, b) with 3 replicates each.
		const cells = {
			'0,0': [3, 4, 5],
			'0,1': [6, 6, 9],
			'1,0': [4, 7, 7],
			'1,1': [12, 10, 11],
		};
		const a = [];
		const b = [];
		const y = [];
		for (const [key, values] of Object.entries(cells)) {
			const [ai, bi] = key.split(',').map(Number);
			for (const value of values) {
				a.push(ai);
				b.push(bi);
				y.push(value);
			}
		}
		const mean = (v) => v.reduce((s, x) => s + x, 0) / v.length;
		const grand = mean(y);
		const cellMean = (ai, bi) => mean(cells[`${ai},${bi}`]);
		const aMean = (ai) => (cellMean(ai, 0) + cellMean(ai, 1)) / 2;
		const bMean = (bi) => (cellMean(0, bi) + cellMean(1, bi)) / 2;
		const r = 3;
		const ssA = 2 * r * ((aMean(0) - grand) ** 2 + (aMean(1) - grand) ** 2);
		const ssB = 2 * r * ((bMean(0) - grand) ** 2 + (bMean(1) - grand) ** 2);
		let ssAB = 0;
		let ssE = 0;
		for (const ai of [0, 1])
			for (const bi of [0, 1]) {
				ssAB += r * (cellMean(ai, bi) - aMean(ai) - bMean(bi) + grand) ** 2;
				for (const value of cells[`${ai},${bi}`]) ssE += (value - cellMean(ai, bi)) ** 2;
			}
		for (const type of [1, 2]) {
			const table = anova({ a, b }, y, { type });
			expect(table.rows.map((row) => row.term)).toEqual(['a', 'b', 'a:b']);
			expect(table.rows[0].sumSq).toBeCloseTo(ssA, 11);
			expect(table.rows[1].sumSq).toBeCloseTo(ssB, 11);
			expect(table.rows[2].sumSq).toBeCloseTo(ssAB, 11);
			expect(table.residual.sumSq).toBeCloseTo(ssE, 11);
			expect(table.residual.df).toBe(8);
			const F = ssA / (ssE / 8);
			expect(table.rows[0].F).toBeCloseTo(F, 9);
			expect(table.rows[0].p).toBeCloseTo(fSurvival(F, 1, 8), 12);
		}
	});

	it('an unbalanced 2×2 design: Type I is sequential, Type II conditions on the other main effect', () => {
		const a = [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1];
		const b = [0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 1, 1];
		const y = [2, 3, 6, 5, 7, 4, 5, 3, 4, 6, 11, 9];
		const n = y.length;
		const sum = (v) => v.reduce((s, x) => s + x, 0);
		// RSS of a model that fits one mean per group.
		const withinGroups = (key) => {
			const groups = new Map();
			y.forEach((value, i) => {
				const k = key(i);
				if (!groups.has(k)) groups.set(k, []);
				groups.get(k).push(value);
			});
			let rss = 0;
			for (const values of groups.values()) {
				const m = sum(values) / values.length;
				for (const value of values) rss += (value - m) ** 2;
			}
			return rss;
		};
		const rss1 = withinGroups(() => 0);
		const rssA = withinGroups((i) => a[i]);
		const rssB = withinGroups((i) => b[i]);
		const rssCells = withinGroups((i) => `${a[i]},${b[i]}`);
		// RSS of y ~ 1 + a + b: solve the 3×3 normal equations by Cramer's rule.
		const x = y.map((_, i) => [1, a[i], b[i]]);
		const xtx = [0, 1, 2].map((r) => [0, 1, 2].map((c) => sum(x.map((row) => row[r] * row[c]))));
		const xty = [0, 1, 2].map((r) => sum(x.map((row, i) => row[r] * y[i])));
		const det3 = (m) =>
			m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
			m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
			m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
		const d = det3(xtx);
		const beta = [0, 1, 2].map(
			(k) => det3(xtx.map((row, r) => row.map((v, c) => (c === k ? xty[r] : v)))) / d,
		);
		const rssAdditive = sum(x.map((row, i) => (y[i] - sum(row.map((v, k) => v * beta[k]))) ** 2));

		const typeOne = anova({ a, b }, y, { type: 1 });
		expect(typeOne.rows[0].sumSq).toBeCloseTo(rss1 - rssA, 11);
		expect(typeOne.rows[1].sumSq).toBeCloseTo(rssA - rssAdditive, 11);
		expect(typeOne.rows[2].sumSq).toBeCloseTo(rssAdditive - rssCells, 11);
		expect(typeOne.residual.sumSq).toBeCloseTo(rssCells, 11);
		expect(typeOne.residual.df).toBe(n - 4);

		const typeTwo = anova({ a, b }, y, { type: 2 });
		expect(typeTwo.rows[0].sumSq).toBeCloseTo(rssB - rssAdditive, 11);
		expect(typeTwo.rows[1].sumSq).toBeCloseTo(rssA - rssAdditive, 11);
		expect(typeTwo.rows[2].sumSq).toBeCloseTo(rssAdditive - rssCells, 11);
		// The design is unbalanced, so the two types really differ for a.
		expect(Math.abs(typeTwo.rows[0].sumSq - typeOne.rows[0].sumSq)).toBeGreaterThan(0.1);
	});

	it('matches statsmodels’ anova_lm, typ=1 and typ=2, on a three-factor dataset', () => {
		const { factors, y } = threeFactorData();
		// statsmodels 0.15.0: anova_lm(smf.ols('y ~ (a+b+c)**3', df).fit(), typ=1 / typ=2)
		const expected = {
			1: {
				sumSq: [
					28.95679131937653, 2.1605426456123613, 1.1354506710397732, 0.5316939936570676,
					0.5766092921556748, 0.0259494697476564, 0.09531393253723457,
				],
				p: [
					3.714468086904763e-14, 4.7906102868742496e-6, 0.00016599748109845874,
					0.004144446457051596, 0.0030956739885941893, 0.47113589618819657, 0.1763503381858326,
				],
			},
			2: {
				sumSq: [
					19.295926439208447, 1.6128736108986261, 1.2704021902141462, 0.5139075800786104,
					0.591853096906377, 0.025949469747656044, 0.0953139325372347,
				],
				p: [
					8.675753575222205e-13, 2.6128771165605302e-5, 9.406531958344737e-5, 0.004667040077012681,
					0.002810888590221572, 0.47113589618819945, 0.17635033818583234,
				],
			},
		};
		for (const type of [1, 2]) {
			const table = anova(factors, y, { type });
			expect(table.residual.sumSq).toBeCloseTo(0.7620898926451289, 12);
			expect(table.residual.df).toBe(16);
			table.rows.forEach((row, j) => {
				expect(row.sumSq).toBeCloseTo(expected[type].sumSq[j], 11);
				expect(relative(row.p, expected[type].p[j])).toBeLessThan(1e-8);
			});
		}
	});
});

/**
 * 24 rows of three factors in [0, 1] with interactions and deterministic noise.
 * The same rows in Python, for statsmodels:
 *   for i in range(24): a=(i%4)/3; b=((i*7)%5)/4; c=(i*3)%2
 *                       y=1+2*a-b+0.5*a*b+c*a+0.3*math.sin(i)
 */
function threeFactorData() {
	const a = [];
	const b = [];
	const c = [];
	const y = [];
	for (let i = 0; i < 24; i++) {
		a.push((i % 4) / 3);
		b.push(((i * 7) % 5) / 4);
		c.push((i * 3) % 2);
		y.push(1 + 2 * a[i] - b[i] + 0.5 * a[i] * b[i] + c[i] * a[i] + 0.3 * Math.sin(i));
	}
	return { factors: { a, b, c }, y };
}
