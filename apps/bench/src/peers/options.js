// The peers block's settings from the command line (sweep.js parseOptions calls it).
// The default run has a short block (2 rounds × 3 frames); `--peers` runs only
// the peers, with the run's --rounds and --frames; --full draws the thesis's 10 %
// cloud (1,146,222 points, about 0.5 s a frame per engine on SwiftShader).

export const PEER_OPTIONS = {
	peers: { type: 'boolean', default: false },
	'no-peers': { type: 'boolean', default: false },
	'peers-points': { type: 'string' },
	'peers-scale': { type: 'string' },
};

export const PEER_USAGE = `  --peers                only the peers block: this project, three.js, X3DOM and X_ITE on one
                         cloud and path, with --rounds and --frames (the default run has a
                         short block: 2 rounds × 3 frames)
  --no-peers             no peers block
  --peers-points n       points of the peers' cloud (default 100000; --full 1146222)
  --peers-scale s        their PointProperties scale = max (default 30; min 1, --attenuation)
`;

export const DEFAULT_PEER_POINTS = 100000;
export const FULL_PEER_POINTS = 1146222;

/**
 * @param {Record<string, any>} values  parseArgs values
 * @param {{ full: boolean, rounds: number, frames: number, number: (text: string, name: string) => number }} run
 * @returns {{ points: number, scale: number, rounds: number, frames: number } | null}
 */
export function peerOptions(values, { full, rounds, frames, number }) {
	if (values['no-peers'] && !values.peers) return null;
	const only = values.peers;
	const scale = Number(values['peers-scale'] ?? 30);
	if (!(scale >= 1))
		throw new Error(`bench: --peers-scale needs a number ≥ 1, got ${values['peers-scale']}`);
	return {
		points: number(
			values['peers-points'] ?? String(full ? FULL_PEER_POINTS : DEFAULT_PEER_POINTS),
			'peers-points',
		),
		scale,
		rounds: only ? rounds : 2,
		frames: only ? frames : 3,
	};
}
