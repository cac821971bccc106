// Every conformance scene (real X3D written by others) loads, warns only about
// what lies outside the importer's node set or is missing from the corpus, and
// builds something to draw unless everything drawable is out of scope.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';
import {
	conformanceRoot,
	conformanceScenes,
	drawsNothing,
	expectedWarningKind,
} from '../support/conformance.js';

let server;
beforeAll(async () => {
	server = await startServer({ root: conformanceRoot });
});
afterAll(() => server?.close());

describe('conformance corpus', () => {
	it('has the scenes the MANIFEST lists', () => {
		expect(conformanceScenes.length).toBe(24);
	});

	for (const scene of conformanceScenes) {
		it(`loads ${scene.replace(/^[^/]+\/(test\/(regression-suite\/test\/cases\/)?)?/, '')}`, async () => {
			const result = await new X3DLoader().loadAsync(server.url + scene);
			const unexpected = result.warnings.filter((w) => !expectedWarningKind(w)).map(String);
			expect(unexpected).toEqual([]);
			expect(result.warnings.filter((w) => w.severity === 'error').map(String)).toEqual([]);
			if (drawsNothing[scene]) expect(result.stats.drawCalls).toBe(0);
			else expect(result.stats.drawCalls).toBeGreaterThan(0);
		});
	}
});
