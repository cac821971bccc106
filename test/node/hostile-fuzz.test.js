// A CI-sized run of the hostile-scene fuzz campaign (packages/x3d-loader/bench/fuzz):
// cases of all six families, each in a worker with a timeout, must load with
// nothing non-finite in the result or fail with an X3DLoadError, fetching nothing
// outside the origin policy. The full campaign (10,000 cases) is
// `node packages/x3d-loader/bench/fuzz/fuzz.js`.
import { describe, expect, it } from 'vitest';
import { FAMILIES } from '../../packages/x3d-loader/bench/fuzz/cases.js';
import { formatTable, runCampaign } from '../../packages/x3d-loader/bench/fuzz/fuzz.js';

describe('hostile-scene fuzz, CI subset', () => {
	it('every case of every family ends in a clean result', { timeout: 600_000 }, async () => {
		// A seed of its own, 8 cases a family; a generous time limit for shared CI machines
		// (the 5 s target is the full campaign's).
		const results = await runCampaign({ count: 48, seed: 20261218, workers: 1, timeout: 30_000 });
		expect(new Set(results.map((r) => r.family))).toEqual(new Set(FAMILIES));
		const failures = results.filter((r) => r.outcome !== 'loaded' && r.outcome !== 'X3DLoadError');
		expect(failures, formatTable(results)).toEqual([]);
		// Both ends happen: scenes that load despite their damage, and scenes that are refused.
		expect(results.some((r) => r.outcome === 'loaded')).toBe(true);
		expect(results.some((r) => r.outcome === 'X3DLoadError')).toBe(true);
	});
});
