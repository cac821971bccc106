// The peers block's numbers: per engine, frame and load time summaries and the
// image difference; per peer, the ratios of this project's engine to it. Frame
// times along the path vary several-fold with the view, and a shared machine
// drifts between rounds, so a ratio is the median of per-frame ratios of frames
// drawn in the same round at the same camera time (load times: the same round).
import { median, summarize } from '../stats/descriptive.js';

const frameKey = (sample) => `${sample.round}|${sample.time}`;

/**
 * Median over paired frames of a / b, pairs being frames of `a` and `b` in the
 * same round at the same camera time.
 * @param {{ peer: string, round: number, time: number }[]} samples
 * @param {string} a  peer id (numerator)
 * @param {string} b  peer id (denominator)
 * @param {string} [field]  the sample's value (wallMs, gpuMs)
 * @returns {{ ratio: number, pairs: number }}
 */
export function pairedRatio(samples, a, b, field = 'wallMs') {
	const denominators = new Map();
	for (const sample of samples) {
		if (sample.peer === b && sample[field] != null)
			denominators.set(frameKey(sample), sample[field]);
	}
	const ratios = [];
	for (const sample of samples) {
		if (sample.peer !== a || sample[field] == null) continue;
		const denominator = denominators.get(frameKey(sample));
		if (denominator > 0) ratios.push(sample[field] / denominator);
	}
	return { ratio: ratios.length ? median(ratios) : NaN, pairs: ratios.length };
}

/** Median over rounds of a's load time / b's in the same round. */
export function pairedLoadRatio(loads, a, b) {
	const byRound = new Map(loads.filter((l) => l.peer === b).map((l) => [l.round, l.ms]));
	const ratios = loads
		.filter((l) => l.peer === a && byRound.get(l.round) > 0)
		.map((l) => l.ms / byRound.get(l.round));
	return { ratio: ratios.length ? median(ratios) : NaN, pairs: ratios.length };
}

/**
 * One row per engine: wall and GPU frame time summaries, load time (median over
 * rounds), image difference from its `ours` engine, and ours / it.
 * @param {Awaited<ReturnType<typeof import('./run.js').runPeers>>} peers
 */
export function peerSummaries(peers) {
	const { samples, loads, errors } = peers;
	return peers.peers.map((peer) => {
		const own = samples.filter((s) => s.peer === peer.id);
		const error = errors.find((e) => e.peer === peer.id);
		return {
			peer,
			setup: peers.setups[peer.id] ?? {},
			wall: summarize(own.map((s) => s.wallMs)),
			gpu: summarize(own.map((s) => s.gpuMs).filter((ms) => ms != null)),
			load: summarize(loads.filter((l) => l.peer === peer.id).map((l) => l.ms)),
			error,
			ratio: peer.ours ? pairedRatio(samples, peer.ours, peer.id) : null,
			gpuRatio: peer.ours ? pairedRatio(samples, peer.ours, peer.id, 'gpuMs') : null,
			loadRatio: peer.ours ? pairedLoadRatio(loads, peer.ours, peer.id) : null,
		};
	});
}

/** Median frame time of each peer at each camera time (over rounds): the figure's lines. */
export function frameTimesAlongPath(peers) {
	const times = [...new Set(peers.samples.map((s) => s.time))].sort((a, b) => a - b);
	return peers.peers.map((peer) => ({
		peer,
		points: times.map((time) => [
			time,
			median(
				peers.samples.filter((s) => s.peer === peer.id && s.time === time).map((s) => s.wallMs),
			),
		]),
	}));
}
