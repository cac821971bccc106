// The sweep's plan: the grid of Table 3.2 (or a CI-sized one), the order the
// conditions run in, and the animation times frames are rendered at.
import { parseArgs } from 'node:util';
import { PEER_OPTIONS, PEER_USAGE, peerOptions } from './peers/options.js';
import { budgetsFor, FULL_BUDGET_POINTS } from './budget.js';

/** Table 3.2: 10, 20, 50 and 100 % of the survey; textures by edge length, 0 = none. */
export const FULL_GRID = Object.freeze({
	points: [1146222, 2292445, 5731114, 11462229],
	scales: [1, 10, 20, 30],
	textures: [0, 96, 192, 480, 960, 2400, 4800],
	lights: [0, 1],
});

/** A grid for CI machines without a GPU (SwiftShader, 1–3 M points/s): a few minutes. */
export const DEFAULT_GRID = Object.freeze({
	points: [20000, 50000, 100000],
	scales: [1, 10, 20, 30],
	textures: [0, 96, 480],
	lights: [0, 1],
});

const OPTIONS = {
	full: { type: 'boolean', default: false },
	points: { type: 'string' },
	scales: { type: 'string' },
	textures: { type: 'string' },
	lights: { type: 'string' },
	rounds: { type: 'string' },
	frames: { type: 'string' },
	duration: { type: 'string' },
	attenuation: { type: 'string' },
	width: { type: 'string' },
	height: { type: 'string' },
	'error-frames': { type: 'string' },
	'baseline-points': { type: 'string' },
	'baseline-sizes': { type: 'string' },
	'no-baselines': { type: 'boolean', default: false },
	'no-sweep': { type: 'boolean', default: false },
	'no-budget': { type: 'boolean', default: false },
	'budget-points': { type: 'string' },
	budgets: { type: 'string' },
	'budget-frames': { type: 'string' },
	'budget-repeats': { type: 'string' },
	'budget-size': { type: 'string' },
	'density-scale': { type: 'string' },
	'min-node-pixels': { type: 'string' },
	'density-growth': { type: 'string' },
	'density-sizes': { type: 'string' },
	cloud: { type: 'string' },
	'metres-per-unit': { type: 'string' },
	seed: { type: 'string' },
	out: { type: 'string' },
	images: { type: 'boolean', default: false },
	help: { type: 'boolean', short: 'h', default: false },
	...PEER_OPTIONS,
};

export const USAGE = `pnpm bench [-- options]

  --full                 the thesis's grid (Table 3.2) instead of the CI-sized default
  --points a,b,…         point counts            (default 20000,50000,100000)
  --scales a,b,…         pointSizeScaleFactor    (default 1,10,20,30; max = scale, min 1)
  --textures a,b,…       sprite edge in px, 0 = none (default 0,96,480)
  --lights 0,1           light off / on (sphere lighting, one DirectionalLight)
  --rounds n             passes along the camera path per condition (default 3; thesis 100)
  --frames n             frames per pass (default 5; thesis 10, one a second)
  --duration s           the animation's cycleInterval (default 10)
  --attenuation a,b,c    PointProperties attenuation (default 1,0,0.01, the thesis's)
  --width w --height h   canvas in CSS px (default 320×200, the thesis's 16:10)
  --error-frames n       frames per condition compared with the reference image (default 3, 0 = off)
  --baseline-points n    points for the baselines (default: the grid's smallest count ≥ 100000)
  --baseline-sizes a,…   point sizes in px for the baselines (default 1,10)
  --no-baselines         skip the PointsMaterial / feature-cost comparison
  --no-sweep             only the baselines (and the budget sweep)
  --no-budget            skip the budget sweep (streaming octree under point budgets)
  --budget-points n      the budget sweep's cloud (default 400000; --full: 11462229, the thesis's largest)
  --budgets a,b,…        point budgets (default 0.25, 0.5, 1, 2, 4 M, scaled to the cloud's share of 11.46 M)
  --budget-frames n      camera times along the path (default 3; --full 5)
  --budget-repeats n     timed frames per time (default 2)
  --budget-size WxH      the budget sweep's canvas (default 1280x720)
  --density-scale k      density sizes: splats of k spacings (default 2, the material's)
  --min-node-pixels n    nodes projecting smaller are not drawn (default 50, the loader's)
  --density-growth b     density sizes: at most 1 + b · (growth − 1) × PointProperties' size (the material's default)
  --density-sizes list   off,on (default both)
  --cloud file.x3d       another survey: an X3D scene with a POINTS BinaryGeometry
                         (tools/ply-to-binarygeometry.js makes one from a PLY)
  --metres-per-unit k    its unit (default 1; the default Autzen survey is in feet)
  --seed n               seed of the subsampling and jitter (default 1)
  --out dir              report folder (default apps/bench/results/<timestamp>)
  --images               also save every reference frame as PNG (and the budget sweep's middle frames)
${PEER_USAGE}`;

const list = (text) =>
	text
		.split(',')
		.map((item) => item.trim())
		.filter(Boolean)
		.map((item) => {
			const value = Number(item);
			if (!Number.isFinite(value)) throw new Error(`bench: not a number: ${item}`);
			return value;
		});

const positiveInteger = (text, name, min = 1) => {
	const value = Number(text);
	if (!Number.isInteger(value) || value < min) {
		throw new Error(`bench: --${name} needs a whole number ≥ ${min}, got ${text}`);
	}
	return value;
};

function attenuationOf(text) {
	const values = list(text.replace(/\s+/g, ','));
	if (values.length !== 3 || values.some((v) => v < 0)) {
		throw new Error(`bench: --attenuation needs three numbers ≥ 0, got ${text}`);
	}
	return values;
}

/** The smallest count of the grid with at least 100,000 points, else its largest. */
function defaultBaselinePoints(points) {
	const sorted = [...points].sort((a, b) => a - b);
	return sorted.find((count) => count >= 100000) ?? sorted[sorted.length - 1];
}

/** The budget sweep's options (see budget.js). */
function budgetOptions(values) {
	const budgetPoints = positiveInteger(
		values['budget-points'] ?? String(values.full ? FULL_BUDGET_POINTS : 400000),
		'budget-points',
	);
	const [width, height] = (values['budget-size'] ?? '1280x720')
		.split('x')
		.map((v) => positiveInteger(v, 'budget-size'));
	return {
		budget: !values['no-budget'] && !values.peers,
		budgetPoints,
		budgets: values.budgets ? list(values.budgets) : budgetsFor(budgetPoints),
		budgetFrames: positiveInteger(
			values['budget-frames'] ?? (values.full ? '5' : '3'),
			'budget-frames',
		),
		budgetRepeats: positiveInteger(values['budget-repeats'] ?? '2', 'budget-repeats'),
		budgetWidth: width,
		budgetHeight: height,
		densityScale: Number(values['density-scale'] ?? 2),
		minNodePixels: Number(values['min-node-pixels'] ?? 50),
		densityGrowth: values['density-growth'] === undefined ? null : Number(values['density-growth']),
		densitySizes: (values['density-sizes'] ?? 'off,on').split(',').map((v) => v.trim() === 'on'),
	};
}

/** Command-line arguments to the run's options. pnpm passes a literal `--` through. */
export function parseOptions(argv) {
	const { values } = parseArgs({
		args: argv.filter((arg) => arg !== '--'),
		options: OPTIONS,
		strict: true,
	});
	const base = values.full ? FULL_GRID : DEFAULT_GRID;
	const grid = {
		points: values.points ? list(values.points) : [...base.points],
		scales: values.scales ? list(values.scales) : [...base.scales],
		textures: values.textures ? list(values.textures) : [...base.textures],
		lights: values.lights ? list(values.lights) : [...base.lights],
	};
	for (const count of grid.points) positiveInteger(count, 'points');
	for (const light of grid.lights) {
		if (light !== 0 && light !== 1) throw new Error(`bench: --lights takes 0 and 1, got ${light}`);
	}
	const rounds = positiveInteger(values.rounds ?? '3', 'rounds');
	const frames = positiveInteger(values.frames ?? '5', 'frames');
	return {
		help: values.help,
		full: values.full,
		grid,
		rounds,
		frames,
		duration: Number(values.duration ?? 10),
		attenuation: attenuationOf(values.attenuation ?? '1,0,0.01'),
		width: positiveInteger(values.width ?? '320', 'width'),
		height: positiveInteger(values.height ?? '200', 'height'),
		errorFrames: positiveInteger(values['error-frames'] ?? '3', 'error-frames', 0),
		baselines: !values['no-baselines'] && !values.peers,
		sweep: !values['no-sweep'] && !values.peers,
		peers: peerOptions(values, { full: values.full, rounds, frames, number: positiveInteger }),
		...budgetOptions(values),
		baselinePoints: positiveInteger(
			values['baseline-points'] ?? String(defaultBaselinePoints(grid.points)),
			'baseline-points',
		),
		baselineSizes: list(values['baseline-sizes'] ?? '1,10'),
		cloud: values.cloud ?? null,
		metresPerUnit: Number(values['metres-per-unit'] ?? 1),
		seed: positiveInteger(values.seed ?? '1', 'seed'),
		out: values.out ?? null,
		images: values.images,
	};
}

/**
 * Animation times (s) of every frame: round r of R, frame k of F at
 * duration · (k + (r + ½)/R) / F — once a second for F = 10 over 10 s, like the
 * thesis's FPS samples, with later rounds filling in between.
 */
export function frameTimes({ rounds, frames, duration }) {
	return Array.from({ length: rounds }, (_, r) =>
		Array.from({ length: frames }, (_, k) => (duration * (k + (r + 0.5) / rounds)) / frames),
	);
}

/** The times of the frames compared with the reference image: evenly along the path. */
export function errorTimes({ errorFrames, duration }) {
	return Array.from({ length: errorFrames }, (_, e) => (duration * (e + 0.5)) / errorFrames);
}

/**
 * Conditions grouped by what needs a new scene (points × texture), the largest
 * point count first: it is the reference image of the others. Within a scene,
 * scale and light change on the loaded material, as the thesis's sliders did,
 * and each round runs every one of them before the next, so that slow drifts of
 * the machine spread over all conditions.
 * @returns {{ points: number, texture: number, conditions: { scale: number, light: number }[] }[]}
 */
export function sceneGroups(grid) {
	const points = [...new Set(grid.points)].sort((a, b) => b - a);
	const conditions = grid.lights.flatMap((light) => grid.scales.map((scale) => ({ scale, light })));
	return points.flatMap((count) =>
		grid.textures.map((texture) => ({ points: count, texture, conditions })),
	);
}

/** A sprite's name in reports: its edge squared, or none. */
export const textureName = (edge) => (edge ? `${edge}²` : 'none');

/** One key per condition, the same in the page and the report. */
export function conditionKey({ points, scale, texture, light }) {
	return `${points}|${scale}|${texture}|${light}`;
}
