// Ordinary least squares and the multi-way ANOVA of the thesis (chapter 4):
// continuous factors, every interaction as a product column, one degree of
// freedom per term, like statsmodels' `ols('fps ~ a * b * c * d')` + `anova_lm`.
// Fits use a Householder QR decomposition in float64, never the normal equations.
import { chiSquare2Survival, fSurvival, tTwoSided } from './distributions.js';

const RANK_TOLERANCE = 1e-10;

/**
 * Householder QR of the n×p design given as p columns; returns R (p×p, row-major)
 * and Qᵀy. Throws when a column is a linear combination of the earlier ones.
 * @param {Float64Array[]} columns
 * @param {ArrayLike<number>} y
 * @param {string[]} [names] for the error message
 */
export function decompose(columns, y, names = []) {
	const n = y.length;
	const p = columns.length;
	if (n <= p) throw new Error(`OLS: ${n} observations cannot fit ${p} parameters`);
	const a = columns.map((column) => Float64Array.from(column));
	const qty = Float64Array.from(y);
	const r = new Float64Array(p * p);
	let largestDiagonal = 0;
	for (let k = 0; k < p; k++) {
		const column = a[k];
		let norm2 = 0;
		for (let i = k; i < n; i++) norm2 += column[i] * column[i];
		const norm = Math.sqrt(norm2);
		const alpha = column[k] > 0 ? -norm : norm;
		// The reflector u = x − αe₁ lives in column[k..n).
		column[k] -= alpha;
		const uNorm2 = norm2 - 2 * alpha * (column[k] + alpha) + alpha * alpha;
		largestDiagonal = Math.max(largestDiagonal, norm);
		if (norm <= RANK_TOLERANCE * largestDiagonal || uNorm2 === 0) {
			throw new Error(
				`OLS: the column ${names[k] ?? k} is collinear with the ones before it (a factor with one level?)`,
			);
		}
		const reflect = (target) => {
			let dot = 0;
			for (let i = k; i < n; i++) dot += column[i] * target[i];
			const scale = (2 * dot) / uNorm2;
			for (let i = k; i < n; i++) target[i] -= scale * column[i];
		};
		for (let j = k + 1; j < p; j++) reflect(a[j]);
		reflect(qty);
		r[k * p + k] = alpha;
		for (let j = k + 1; j < p; j++) r[k * p + j] = a[j][k];
	}
	return { r, qty, n, p };
}

/** Residual sum of squares of the least-squares fit of y on these columns. */
export function residualSumOfSquares(columns, y, names) {
	const { qty, p, n } = decompose(columns, y, names);
	let rss = 0;
	for (let i = p; i < n; i++) rss += qty[i] * qty[i];
	return rss;
}

/**
 * OLS with the summary statistics of statsmodels' OLS summary (Table 4.1 of the
 * thesis), except Omnibus. The first column must be the intercept (all ones).
 * @param {Float64Array[]} columns
 * @param {string[]} names
 * @param {ArrayLike<number>} y
 */
export function fitOLS(columns, names, y) {
	const { r, qty, n, p } = decompose(columns, y, names);
	const coefficients = backSubstitute(r, qty, p);
	const residuals = new Float64Array(n);
	let meanY = 0;
	for (let i = 0; i < n; i++) meanY += y[i] / n;
	let rss = 0;
	let tss = 0;
	for (let i = 0; i < n; i++) {
		let fitted = 0;
		for (let j = 0; j < p; j++) fitted += columns[j][i] * coefficients[j];
		residuals[i] = y[i] - fitted;
		rss += residuals[i] * residuals[i];
		tss += (y[i] - meanY) * (y[i] - meanY);
	}
	const dfModel = p - 1;
	const dfResid = n - p;
	const sigma2 = rss / dfResid;
	const rInverse = invertUpperTriangular(r, p);
	const terms = names.map((name, j) => {
		// Var(β) = σ² (RᵀR)⁻¹ = σ² R⁻¹R⁻ᵀ: row j of R⁻¹ dotted with itself.
		let variance = 0;
		for (let k = j; k < p; k++) variance += rInverse[j * p + k] ** 2;
		const standardError = Math.sqrt(sigma2 * variance);
		const t = coefficients[j] / standardError;
		return { name, coefficient: coefficients[j], standardError, t, p: tTwoSided(t, dfResid) };
	});
	const r2 = 1 - rss / tss;
	const fStatistic = (tss - rss) / dfModel / sigma2;
	const singular = singularValuesOfUpperTriangular(r, p);
	return {
		n,
		terms,
		coefficients,
		residuals,
		rss,
		tss,
		dfModel,
		dfResid,
		r2,
		adjustedR2: 1 - ((1 - r2) * (n - 1)) / dfResid,
		fStatistic,
		fPValue: fSurvival(fStatistic, dfModel, dfResid),
		// statsmodels' "Cond. No.": the 2-norm condition number of the design.
		conditionNumber: singular[0] / singular[singular.length - 1],
		durbinWatson: durbinWatson(residuals),
		...jarqueBera(residuals),
	};
}

function backSubstitute(r, b, p) {
	const x = new Float64Array(p);
	for (let i = p - 1; i >= 0; i--) {
		let sum = b[i];
		for (let j = i + 1; j < p; j++) sum -= r[i * p + j] * x[j];
		x[i] = sum / r[i * p + i];
	}
	return x;
}

function invertUpperTriangular(r, p) {
	const inverse = new Float64Array(p * p);
	for (let column = 0; column < p; column++) {
		const unit = new Float64Array(p);
		unit[column] = 1;
		const x = backSubstitute(r, unit, p);
		for (let row = 0; row < p; row++) inverse[row * p + column] = x[row];
	}
	return inverse;
}

/** Singular values of R (those of the design), largest first, via Jacobi on RᵀR. */
function singularValuesOfUpperTriangular(r, p) {
	const gram = new Float64Array(p * p);
	for (let i = 0; i < p; i++)
		for (let j = 0; j < p; j++) {
			let sum = 0;
			for (let k = 0; k <= Math.min(i, j); k++) sum += r[k * p + i] * r[k * p + j];
			gram[i * p + j] = sum;
		}
	return symmetricEigenvalues(gram, p)
		.map((value) => Math.sqrt(Math.max(value, 0)))
		.sort((x, y) => y - x);
}

/** Eigenvalues of a symmetric p×p matrix (row-major) by cyclic Jacobi rotations. */
export function symmetricEigenvalues(matrix, p) {
	const a = Float64Array.from(matrix);
	for (let sweep = 0; sweep < 100; sweep++) {
		let offDiagonal = 0;
		for (let i = 0; i < p; i++) for (let j = i + 1; j < p; j++) offDiagonal += a[i * p + j] ** 2;
		if (offDiagonal < 1e-30) break;
		for (let i = 0; i < p; i++) {
			for (let j = i + 1; j < p; j++) {
				const aij = a[i * p + j];
				if (aij === 0) continue;
				const theta = (a[j * p + j] - a[i * p + i]) / (2 * aij);
				const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
				const c = 1 / Math.sqrt(t * t + 1);
				const s = t * c;
				for (let k = 0; k < p; k++) {
					const aki = a[k * p + i];
					const akj = a[k * p + j];
					a[k * p + i] = c * aki - s * akj;
					a[k * p + j] = s * aki + c * akj;
				}
				for (let k = 0; k < p; k++) {
					const aik = a[i * p + k];
					const ajk = a[j * p + k];
					a[i * p + k] = c * aik - s * ajk;
					a[j * p + k] = s * aik + c * ajk;
				}
			}
		}
	}
	return Array.from({ length: p }, (_, i) => a[i * p + i]);
}

export function durbinWatson(residuals) {
	let numerator = 0;
	let denominator = residuals[0] ** 2;
	for (let i = 1; i < residuals.length; i++) {
		numerator += (residuals[i] - residuals[i - 1]) ** 2;
		denominator += residuals[i] ** 2;
	}
	return numerator / denominator;
}

/** Skew, kurtosis (not excess) and the Jarque–Bera test, as statsmodels computes them. */
export function jarqueBera(residuals) {
	const n = residuals.length;
	let mean = 0;
	for (const e of residuals) mean += e / n;
	let m2 = 0;
	let m3 = 0;
	let m4 = 0;
	for (const e of residuals) {
		const d = e - mean;
		m2 += (d * d) / n;
		m3 += (d * d * d) / n;
		m4 += (d * d * d * d) / n;
	}
	const skew = m3 / m2 ** 1.5;
	const kurtosis = m4 / (m2 * m2);
	const jb = (n / 6) * (skew * skew + (kurtosis - 3) ** 2 / 4);
	return { skew, kurtosis, jarqueBera: jb, jarqueBeraPValue: chiSquare2Survival(jb) };
}

/**
 * Every non-empty product of the factors, in patsy's order for `a * b * c`: main
 * effects, then two-way, three-way… interactions, each in factor order.
 * @param {string[]} factorNames
 * @returns {{ name: string, factors: string[] }[]}
 */
export function factorialTerms(factorNames) {
	const terms = [];
	const count = factorNames.length;
	for (let mask = 1; mask < 1 << count; mask++) {
		const factors = factorNames.filter((_, i) => mask & (1 << i));
		terms.push({ factors, mask });
	}
	const order = (term) => term.factors.length;
	const indices = (term) => term.factors.map((f) => factorNames.indexOf(f));
	terms.sort((x, y) => {
		if (order(x) !== order(y)) return order(x) - order(y);
		const ix = indices(x);
		const iy = indices(y);
		for (let i = 0; i < ix.length; i++) if (ix[i] !== iy[i]) return ix[i] - iy[i];
		return 0;
	});
	return terms.map(({ factors }) => ({ name: factors.join(':'), factors }));
}

/**
 * The design of y ~ f1 * f2 * … (intercept, main effects, all interactions).
 * @param {Record<string, ArrayLike<number>>} factors  equal-length columns
 */
export function factorialDesign(factors) {
	const factorNames = Object.keys(factors);
	const n = factors[factorNames[0]].length;
	const terms = factorialTerms(factorNames);
	const columns = terms.map(({ factors: used }) => {
		const column = new Float64Array(n).fill(1);
		for (const name of used) {
			const values = factors[name];
			for (let i = 0; i < n; i++) column[i] *= values[i];
		}
		return column;
	});
	return {
		terms,
		columns: [new Float64Array(n).fill(1), ...columns],
		names: ['Intercept', ...terms.map((term) => term.name)],
	};
}

/**
 * Multi-way ANOVA of y on the factors with all interactions.
 *  - type 1: sequential sums of squares, each term given the ones before it in
 *    factorialTerms order (statsmodels anova_lm's default; what the thesis's
 *    Table 4.2 shows — its sums of squares add up to the total).
 *  - type 2: each term given every term that does not contain it (marginality),
 *    as anova_lm(typ=2) and car::Anova.
 * F = (SS/df) / (RSS/df_resid) of the full model in both.
 * @param {Record<string, ArrayLike<number>>} factors
 * @param {ArrayLike<number>} y
 * @param {{ type?: 1 | 2 }} [options]
 */
export function anova(factors, y, { type = 1 } = {}) {
	const { terms, columns, names } = factorialDesign(factors);
	const full = decompose(columns, y, names);
	let rss = 0;
	for (let i = full.p; i < full.n; i++) rss += full.qty[i] ** 2;
	const dfResid = full.n - full.p;
	const meanSquareError = rss / dfResid;
	const sumsOfSquares =
		type === 1
			? // With the columns in term order, RSS drops by (Qᵀy)_j² when column j joins.
				terms.map((_, j) => full.qty[j + 1] ** 2)
			: terms.map((term) => typeTwoSumOfSquares(term, terms, columns, names, y));
	const rows = terms.map((term, j) => {
		const F = sumsOfSquares[j] / meanSquareError;
		return { term: term.name, sumSq: sumsOfSquares[j], df: 1, F, p: fSurvival(F, 1, dfResid) };
	});
	return { type, rows, residual: { sumSq: rss, df: dfResid } };
}

function typeTwoSumOfSquares(term, terms, columns, names, y) {
	const contains = (other) =>
		other !== term && term.factors.every((factor) => other.factors.includes(factor));
	const keep = (predicate) => {
		const kept = [0]; // the intercept
		terms.forEach((other, j) => {
			if (predicate(other)) kept.push(j + 1);
		});
		return kept;
	};
	const fit = (indices) =>
		residualSumOfSquares(
			indices.map((i) => columns[i]),
			y,
			indices.map((i) => names[i]),
		);
	const withTerm = keep((other) => !contains(other));
	const withoutTerm = keep((other) => other !== term && !contains(other));
	return fit(withoutTerm) - fit(withTerm);
}
