// The few distribution functions the ANOVA needs, in float64: the F distribution's
// survival function through the regularized incomplete beta function, and
// Student's t (two-sided) and χ²(2) from it. Hand-written rather than a
// dependency: forty lines, checked against closed forms and published tables in
// test/node/bench-stats.test.js.

const LANCZOS_G = 7;
// Lanczos coefficients for g = 7, n = 9 (Godfrey), good to about 1e-15.
const LANCZOS = [
	0.99999999999980993, 676.5203681218851, -1259.1392167224028, 771.32342877765313,
	-176.61502916214059, 12.507343278686905, -0.13857109526572012, 9.9843695780195716e-6,
	1.5056327351493116e-7,
];

/** ln Γ(x) for x > 0. */
export function logGamma(x) {
	if (!(x > 0)) throw new RangeError(`logGamma: x must be > 0, got ${x}`);
	if (x < 0.5) return Math.log(Math.PI / Math.sin(Math.PI * x)) - logGamma(1 - x);
	const z = x - 1;
	let sum = LANCZOS[0];
	for (let i = 1; i < LANCZOS.length; i++) sum += LANCZOS[i] / (z + i);
	const t = z + LANCZOS_G + 0.5;
	return 0.5 * Math.log(2 * Math.PI) + (z + 0.5) * Math.log(t) - t + Math.log(sum);
}

const MAX_ITERATIONS = 100_000; // the fraction needs about √max(a, b) terms
const EPSILON = 1e-15;
const TINY = 1e-300;

/** The regularized incomplete beta function I_x(a, b), 0 ≤ x ≤ 1, a, b > 0. */
export function regularizedBeta(x, a, b) {
	if (!(a > 0 && b > 0)) throw new RangeError(`regularizedBeta: a, b must be > 0, got ${a}, ${b}`);
	if (!(x >= 0 && x <= 1)) throw new RangeError(`regularizedBeta: x must be in [0, 1], got ${x}`);
	if (x === 0 || x === 1) return x;
	// The continued fraction converges fast only below the mean; use the symmetry above it.
	if (x > (a + 1) / (a + b + 2)) return 1 - regularizedBeta(1 - x, b, a);
	const logFront =
		a * Math.log(x) + b * Math.log1p(-x) - (logGamma(a) + logGamma(b) - logGamma(a + b));
	return (Math.exp(logFront) * betaContinuedFraction(x, a, b)) / a;
}

// Lentz's method on the continued fraction of I_x(a, b) (Numerical Recipes, 6.4).
function betaContinuedFraction(x, a, b) {
	let c = 1;
	let d = 1 - ((a + b) * x) / (a + 1);
	if (Math.abs(d) < TINY) d = TINY;
	d = 1 / d;
	let result = d;
	for (let m = 1; m <= MAX_ITERATIONS; m++) {
		const m2 = 2 * m;
		// Even step.
		let coefficient = (m * (b - m) * x) / ((a + m2 - 1) * (a + m2));
		d = 1 + coefficient * d;
		if (Math.abs(d) < TINY) d = TINY;
		c = 1 + coefficient / c;
		if (Math.abs(c) < TINY) c = TINY;
		d = 1 / d;
		result *= d * c;
		// Odd step.
		coefficient = (-(a + m) * (a + b + m) * x) / ((a + m2) * (a + m2 + 1));
		d = 1 + coefficient * d;
		if (Math.abs(d) < TINY) d = TINY;
		c = 1 + coefficient / c;
		if (Math.abs(c) < TINY) c = TINY;
		d = 1 / d;
		const delta = d * c;
		result *= delta;
		if (Math.abs(delta - 1) < EPSILON) return result;
	}
	throw new Error(`regularizedBeta: no convergence for x=${x}, a=${a}, b=${b}`);
}

/** P(F > f) for F ~ F(d1, d2): the p value of an F test. */
export function fSurvival(f, d1, d2) {
	if (Number.isNaN(f)) return NaN;
	if (f <= 0) return 1;
	if (f === Infinity) return 0;
	return regularizedBeta(d2 / (d2 + d1 * f), d2 / 2, d1 / 2);
}

/** Two-sided p value of Student's t with `df` degrees of freedom: P(|T| > |t|). */
export function tTwoSided(t, df) {
	return fSurvival(t * t, 1, df);
}

/** P(X > x) for X ~ χ²(2), e.g. the Jarque–Bera test's p value. */
export function chiSquare2Survival(x) {
	return x <= 0 ? 1 : Math.exp(-x / 2);
}
