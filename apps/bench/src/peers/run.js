// The peers block: the same cloud and camera path drawn by this project (text and
// BinaryGeometry), three.js PointsMaterial, X3DOM (text and BinaryGeometry) and
// X_ITE (text), each at its defaults and with antialiasing off. Each round is one
// fresh Chromium in which every engine, in an order rotated per round, opens its
// page, loads the cloud (load time: navigation start → the first frame that shows
// it), and draws the round's frames along the path; the first round also reads
// back whole frames at the compared times, for the image difference.
import { launchBrowser, startServer } from '@pointprops/test/harness';
import { ENGINE_VERSIONS, linkEngines } from '@pointprops/test/harness/engines';
import { openPage } from '../browser.js';
import { createImageError } from '../image-error.js';
import { errorTimes, frameTimes } from '../sweep.js';
import { median } from '../stats/descriptive.js';
import { PEERS, roundOrder } from './engines.js';
import { PAGE_SCRIPTS, WARM_UP_PAGE, writePeerPages } from './pages.js';
import { writePeerScenes } from './scene.js';

const LOAD_TIMEOUT_MS = 300_000;

/**
 * @param {object} run
 * @param {string} run.dir  the run's served folder (survey.js writeRunFiles wrote the cloud there)
 * @param {{ coord: string, color: string }} run.cloud  the peers' point count's .bin files
 * @param {{ box: { center: number[], size: number[] } }} run.survey
 * @param {object} run.path  scene.js cameraPath
 * @param {object} run.options  sweep.js parseOptions (width, height, attenuation, errorFrames, peers)
 * @param {(message: string) => void} [run.log]
 * @param {typeof PEERS} [run.peers]
 */
export async function runPeers({
	dir,
	cloud,
	survey,
	path,
	options,
	log = () => {},
	peers = PEERS,
}) {
	const settings = options.peers;
	const pointProperties = { scale: settings.scale, attenuation: options.attenuation };
	const scenes = await writePeerScenes(dir, cloud, { box: survey.box, path, pointProperties });
	await linkEngines(dir);
	const pages = await writePeerPages(dir, peers, {
		width: options.width,
		height: options.height,
		path,
		scenes,
		cloud: { ...cloud, box: survey.box },
	});
	const rounds = frameTimes({
		rounds: settings.rounds,
		frames: settings.frames,
		duration: path.cycleInterval,
	});
	const comparedTimes = errorTimes({
		errorFrames: Math.max(1, options.errorFrames),
		duration: path.cycleInterval,
	});
	// Minified like the engines' own dist files: load times compare what a site ships.
	const server = await startServer({ root: dir, scripts: PAGE_SCRIPTS, minify: true });
	const loads = [];
	const samples = [];
	const setups = {};
	const images = new Map();
	const pageErrors = [];
	try {
		for (const [round, times] of rounds.entries()) {
			const launched = await launchBrowser({ uncapped: true });
			try {
				await (await openPage(launched.browser, server.url + WARM_UP_PAGE, options)).close();
				for (const peer of roundOrder(peers, round)) {
					const page = await openPage(launched.browser, server.url + pages.get(peer.id), options);
					const call = (name, ...args) =>
						page
							.evaluate((n, a) => window.harness[n](...a), name, args)
							.catch((error) => {
								throw new Error(`bench peers: ${peer.id}: ${name} failed: ${error.message}`, {
									cause: error,
								});
							});
					const setup = await withTimeout(
						call('loaded'),
						LOAD_TIMEOUT_MS,
						() =>
							`bench peers: ${peer.id} showed no cloud in ${LOAD_TIMEOUT_MS / 1000} s: ${page.errors.join('; ') || 'no message'}`,
					);
					const [width, height] = setup.drawingBuffer;
					if (width !== options.width || height !== options.height) {
						throw new Error(
							`bench peers: ${peer.id} draws ${width}×${height}, not ${options.width}×${options.height}`,
						);
					}
					loads.push({ peer: peer.id, round, ms: setup.loadMs });
					const { wall, gpu } = await call('measure', { times });
					wall.forEach((ms, frame) =>
						samples.push({
							peer: peer.id,
							round,
							frame,
							time: times[frame],
							wallMs: ms,
							gpuMs: gpu[frame],
						}),
					);
					if (round === 0) {
						setups[peer.id] = setup;
						const frames = await call('frames', { times: comparedTimes });
						images.set(
							peer.id,
							frames.map((data) => new Uint8Array(Buffer.from(data, 'base64'))),
						);
					}
					pageErrors.push(...page.errors.map((e) => `${peer.id}: ${e}`));
					await page.close();
					log(
						`bench: peers round ${round + 1}/${rounds.length}, ${peer.name}: load ${setup.loadMs.toFixed(0)} ms, median frame ${median(wall).toFixed(1)} ms`,
					);
				}
			} finally {
				await launched.close();
			}
		}
	} finally {
		await server.close();
	}
	return {
		points: scenes.count,
		scale: settings.scale,
		attenuation: options.attenuation,
		frameTimes: rounds,
		errorTimes: comparedTimes,
		engines: ENGINE_VERSIONS,
		peers,
		setups,
		loads,
		samples,
		errors: imageErrors(peers, images, { width: options.width, height: options.height }),
		pageErrors,
	};
}

/**
 * Each peer's frames against the frames of the engine of this project it is
 * compared with (`ours`), at the same camera times; also whether it drew anything,
 * and its middle frame top row first (`image`, kept out of run.json; --images saves it).
 * @param {Map<string, Uint8Array[]>} images  peer id → frames at the compared times, bottom row first
 */
export function imageErrors(peers, images, { width, height }) {
	return peers.map((peer) => {
		const frames = images.get(peer.id) ?? [];
		const drawn = frames.map((frame) => frame.some((value, i) => i % 4 !== 3 && value > 0));
		const reference = peer.ours ? images.get(peer.ours) : null;
		let difference = null;
		if (reference) {
			const error = createImageError();
			frames.forEach((frame, i) => error.add(frame, reference[i]));
			difference = error.result();
		}
		const middle = frames[Math.floor(frames.length / 2)];
		const image = middle ? { width, height, data: topDown(middle, width, height) } : null;
		return { peer: peer.id, against: peer.ours ?? null, drawn, ...difference, image };
	});
}

/** readPixels order (bottom row first) to image order. */
function topDown(data, width, height) {
	const row = width * 4;
	const flipped = new Uint8Array(data.length);
	for (let y = 0; y < height; y++) {
		flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
	}
	return flipped;
}

async function withTimeout(promise, ms, message) {
	let timer;
	const timeout = new Promise((_, reject) => {
		timer = setTimeout(() => reject(new Error(message())), ms);
	});
	try {
		return await Promise.race([promise, timeout]);
	} finally {
		clearTimeout(timer);
	}
}
