// The conformance scenes drawn in a real browser: each scene that builds
// something to draw puts visible pixels on the screen from its first Viewpoint.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { conformanceRoot, conformanceScenes, drawsNothing } from '../support/conformance.js';

let harness;
beforeAll(async () => {
	harness = await openHarness({
		entry: new URL('./pages/conformance.page.js', import.meta.url),
		root: conformanceRoot,
	});
});
afterAll(() => harness?.close());

/** Pixels that differ between two renders by more than 2/255 in a channel. */
function changedPixels(a, b) {
	let changed = 0;
	for (let i = 0; i < a.data.length; i += 4) {
		if (
			Math.abs(a.data[i] - b.data[i]) > 2 ||
			Math.abs(a.data[i + 1] - b.data[i + 1]) > 2 ||
			Math.abs(a.data[i + 2] - b.data[i + 2]) > 2
		)
			changed++;
	}
	return changed;
}

describe('conformance scenes in the browser', () => {
	for (const scene of conformanceScenes.filter((s) => !drawsNothing[s])) {
		it(`draws ${scene.replace(/^[^/]+\/(test\/(regression-suite\/test\/cases\/)?)?/, '')}`, async () => {
			const { full, empty } = await harness.call('render', harness.url + scene, 96);
			expect(changedPixels(new Pixels(full), new Pixels(empty))).toBeGreaterThan(0);
		});
	}
});
