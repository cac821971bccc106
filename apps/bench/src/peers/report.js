// The peers block in the report: the engines' table, the ratios of this project to
// each peer, what makes the pictures differ, the CSVs and the figure.
import { encodePNG } from '../png.js';
import { chart, PALETTE } from '../svg.js';
import { frameTimesAlongPath, peerSummaries } from './analysis.js';
import { csv, fixed, table } from '../tables.js';

const decibels = (value) => (value === Infinity || value == null ? '∞' : fixed(value, 1));

function setupText({ peer, setup }) {
	const parts = [];
	if (setup.materials) parts.push(setup.materials.join(', '));
	if (setup.gammaCorrection) parts.push(`gammaCorrectionDefault ${setup.gammaCorrection}`);
	if (setup.multisampling != null) parts.push(`Multisampling ${setup.multisampling}`);
	if (setup.colorSpace) parts.push(`ColorSpace ${setup.colorSpace}`);
	parts.push(`context antialias ${setup.antialias ? 'on' : 'off'}`);
	if (setup.timings) {
		parts.push(
			`script ran at ${fixed(setup.timings.scriptStart, 0)} ms, scene built at ${fixed(setup.timings.built, 0)} ms`,
		);
	}
	if (peer.antialias === false) parts.push('(AA turned off)');
	return parts.join('; ');
}

/** The markdown section. */
export function peersSection(peers) {
	const rows = peerSummaries(peers);
	const name = (id) => peers.peers.find((p) => p.id === id)?.name ?? id;
	const engines = table(
		[
			'engine',
			'frames',
			'median ms',
			'p10',
			'p90',
			'GPU ms',
			'load ms (median)',
			'against',
			'RMSE',
			'PSNR dB',
			'% px > 2/255',
			'setup',
		],
		rows.map((r) => [
			r.peer.name,
			r.wall.n,
			fixed(r.wall.median),
			fixed(r.wall.p10),
			fixed(r.wall.p90),
			fixed(r.gpu.median),
			fixed(r.load.median, 0),
			r.peer.ours ? name(r.peer.ours) : 'reference',
			fixed(r.error?.rmse),
			r.peer.ours ? decibels(r.error?.psnr) : '',
			r.peer.ours ? fixed(r.error?.differing * 100, 1) : '',
			setupText(r),
		]),
	);
	const ratios = table(
		[
			'ours / peer',
			'frame time (wall)',
			'frame time (GPU)',
			'paired frames',
			'load time',
			'rounds',
		],
		rows
			.filter((r) => r.ratio)
			.map((r) => [
				`${name(r.peer.ours)} / ${r.peer.name}`,
				fixed(r.ratio.ratio, 3),
				fixed(r.gpuRatio.ratio, 3),
				r.ratio.pairs,
				fixed(r.loadRatio.ratio, 3),
				r.loadRatio.pairs,
			]),
	);
	const blank = peers.errors.filter((e) => e.drawn.some((d) => !d)).map((e) => name(e.peer));
	return [
		`## Peers (${peers.points} points, PointProperties scale ${peers.scale}, min 1, attenuation ${peers.attenuation.join(' ')}; X3DOM ${peers.engines.x3dom}, X_ITE ${peers.engines.x_ite})`,
		`The same cloud and camera path in every engine, ${peers.frameTimes.length} round(s) of ${peers.frameTimes[0].length} frames each, one fresh Chromium per round, the engines in an order rotated each round. Frame time: the engine's own whole frame, called synchronously, + a 1×1 readPixels (X3DOM: X3DCanvas.tick; X_ITE: its requestAnimationFrame callback); the first frame of each block dropped. Load time: navigation start → the first frame whose pixels show the cloud. Image difference: ${peers.errorTimes.length} frame(s) at the same camera times against this project's engine of the same geometry.`,
		engines,
		`### Ratios (< 1: this project is faster)\n\nMedians of per-frame ratios of frames drawn in the same round at the same camera time; load times paired by round.\n\n${ratios}`,
		blank.length
			? `Frames with nothing drawn: ${blank.join(', ')}.`
			: 'Every engine drew the cloud in every compared frame.',
		`### Why the pictures differ

- Colour (X3DOM): Environment.gammaCorrectionDefault "linear" takes Color values as linear and gamma-encodes the shader's output, c' = 255·(c/255)^(1/2.2), without decoding them first: a colour of 106 comes out as 171, so X3DOM's cloud is brighter in every point pixel. This project decodes the sRGB colours and the renderer encodes them back, so they reach the canvas as written; X_ITE (ColorSpace LINEAR_WHEN_PHYSICAL_MATERIAL) and three.js do not convert unlit colours at all, and agree with it exactly.
- Antialiasing: X3DOM asks WebGL for an antialiased context (it turns MSAA off only together with SSAO), X_ITE draws into its own 4-sample framebuffer (browser option Multisampling 4) and blits it. A 1 px point then covers about half the samples of its pixel and some of its neighbours', so its colour is halved and smeared (106 → 53 in X_ITE). The AA-off rows (X3DOM: the context asked for without antialias; X_ITE: antialiased="false") remove that.
- Point size: all engines compute clamp(scale / (a + b·r + c·r²), min, max) with r the eye-space distance. X_ITE adds 1 px to untextured points larger than 1 px and gives them a round, alpha-faded rim (its PointSize2.glsl and getPointColor), so its nearest points are larger; X3DOM draws the nearest points smaller than this project (1 px where this project draws 2, seen in the frames, not traced to its source); three.js's PointsMaterial here draws every point at 1 px (no attenuation).
- Depth: near and far planes differ between engines, so where two points fall on one pixel the depth test can keep a different one.`,
	].join('\n\n');
}

/** CSVs, the figure and (with --images) each engine's middle compared frame. */
export function peersFiles(peers, { images = false } = {}) {
	const rows = peerSummaries(peers);
	const files = {
		'peers.csv': csv(
			[
				'engine',
				'frames',
				'median_ms',
				'p10_ms',
				'p90_ms',
				'gpu_median_ms',
				'load_median_ms',
				'against',
				'rmse',
				'psnr_db',
				'differing',
				'ours_over_peer_frame',
				'ours_over_peer_load',
			],
			rows.map((r) => [
				r.peer.id,
				r.wall.n,
				fixed(r.wall.median, 3),
				fixed(r.wall.p10, 3),
				fixed(r.wall.p90, 3),
				fixed(r.gpu.median, 3),
				fixed(r.load.median, 1),
				r.peer.ours ?? '',
				fixed(r.error?.rmse, 4),
				r.error?.psnr === Infinity ? 'inf' : fixed(r.error?.psnr, 2),
				fixed(r.error?.differing, 5),
				r.ratio ? fixed(r.ratio.ratio, 4) : '',
				r.loadRatio ? fixed(r.loadRatio.ratio, 4) : '',
			]),
		),
		'peer-frames.csv': csv(
			['engine', 'round', 'frame', 'time_s', 'wall_ms', 'gpu_ms'],
			peers.samples.map((s) => [
				s.peer,
				s.round,
				s.frame,
				s.time,
				s.wallMs.toFixed(3),
				s.gpuMs?.toFixed(3),
			]),
		),
		'figure-peers.svg': peersFigure(peers, rows),
	};
	if (images) {
		for (const error of peers.errors) {
			if (error.image) {
				const { width, height, data } = error.image;
				files[`peer-${error.peer}.png`] = encodePNG(width, height, Buffer.from(data));
			}
		}
	}
	return files;
}

function peersFigure(peers, rows) {
	const legend = peers.peers.map((peer, i) => ({
		name: `${i + 1}. ${peer.name}`,
		color: PALETTE[i % PALETTE.length],
		dashed: peer.antialias === false,
	}));
	const along = frameTimesAlongPath(peers);
	return chart({
		title: `Peers: ${peers.points} points on the bench's camera path`,
		columns: 3,
		panels: [
			{
				title: 'frame time along the path',
				xLabel: 'camera time on the path (s)',
				yLabel: 'frame ms',
				series: along.map((line, i) => ({ ...legend[i], points: line.points })),
			},
			{
				title: 'image RMSE against frame time',
				xLabel: 'median frame ms',
				yLabel: 'RMSE against this project',
				series: rows.map((r, i) => ({
					...legend[i],
					line: false,
					points: r.peer.ours ? [[r.wall.median, r.error?.rmse ?? NaN]] : [[r.wall.median, 0]],
				})),
			},
			{
				title: 'load time to the first frame',
				xLabel: 'engine (legend number)',
				yLabel: 'median load ms',
				categories: rows.map((_, i) => String(i + 1)),
				series: rows.map((r, i) => ({ ...legend[i], line: false, points: [[i, r.load.median]] })),
			},
		],
		xLabel: '',
		yLabel: '',
		legend,
		note: 'frame ms = the engine’s frame + 1×1 readPixels; RMSE (sRGB 0–255) against this project’s frame of the same geometry (0: reference); dashed: antialiasing off',
	});
}
