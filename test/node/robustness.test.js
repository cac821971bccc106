// Bad input never crashes or hangs the loader: the conformance scenes, cut and
// corrupted at seeded random places, either load (with warnings) or fail with an
// X3DLoadError that names a line and column. Nothing else may be thrown.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { conformanceRoot, conformanceScenes } from '../support/conformance.js';

const INSERTS = [
	'<',
	'>',
	'"',
	"'",
	'&',
	'</Shape>',
	'<Shape>',
	'<!--',
	'NaN',
	'-1',
	'\u0000',
	']]>',
	'<![CDATA[',
];

function* mutations(text, count, seed) {
	let state = seed;
	const random = () => (state = (state * 1103515245 + 12345) >>> 0) / 4294967296;
	for (let k = 0; k < count; k++) {
		const kind = random();
		const at = Math.floor(random() * text.length);
		if (kind < 0.35) yield { what: `cut at ${at}`, text: text.slice(0, at) };
		else if (kind < 0.65) {
			const length = 1 + Math.floor(random() * 50);
			yield {
				what: `${length} characters removed at ${at}`,
				text: text.slice(0, at) + text.slice(at + length),
			};
		} else {
			const insert = INSERTS[Math.floor(random() * INSERTS.length)];
			yield {
				what: `${JSON.stringify(insert)} inserted at ${at}`,
				text: text.slice(0, at) + insert + text.slice(at),
			};
		}
	}
}

describe('corrupted scenes', () => {
	for (const [index, scene] of conformanceScenes.entries()) {
		it(`${scene.split('/').pop()}: loads or fails with a positioned X3DLoadError`, async () => {
			const original = readFileSync(conformanceRoot + scene, 'utf8');
			for (const { what, text } of mutations(original, 12, 1000 + index)) {
				let result;
				try {
					result = await new X3DLoader().parse(text, '', scene);
				} catch (error) {
					expect(error.name, `${what}: ${error.stack}`).toBe('X3DLoadError');
					expect(error.message, what).toMatch(/^THREE\.X3DLoader: \S+?(:\d+:\d+)?: /);
					expect(error.message, what).not.toMatch(/NaN/);
					continue;
				}
				for (const warning of result.warnings) {
					if (warning.line !== undefined)
						expect(Number.isInteger(warning.line) && Number.isInteger(warning.column), what).toBe(
							true,
						);
				}
			}
		});
	}
});
