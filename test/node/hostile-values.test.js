// Non-finite and extreme numbers in every field the builders read (Transform,
// viewpoints, lights, primitives, geometry, interpolators, TimeSensor): each
// is reported where it is parsed and replaced by the field's default, so that no
// NaN or Infinity reaches a matrix, bound, attribute, camera projection (also
// after applyViewpointAspect) or animation track (also after mixer.update).
import { describe, expect, it } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { findNonFinite } from '../../packages/x3d-loader/bench/fuzz/check.js';
import { sceneWith, valueSites } from '../../packages/x3d-loader/bench/fuzz/value-scene.js';

const NON_FINITE = ['NaN', 'inf', '-Infinity', '1e400', '-1e308', '1e39', 'x', '0x'];
const EXTREME = ['3e38', '-3e38', '1e-320', '1e-45', '0', '-1', '1e30'];

/** Replaces the second number of a value (the only one of a scalar). */
const second = (token) => (value) =>
	value
		.split(' ')
		.map((word, i, all) => (i === Math.min(1, all.length - 1) ? token : word))
		.join(' ');

describe('hostile field values', () => {
	it('the scene itself loads cleanly, with animations', async () => {
		const result = await new X3DLoader().parse(
			sceneWith({}, (v) => v),
			'',
			'values.x3d',
		);
		expect(findNonFinite(result)).toEqual([]);
		expect(result.animations.length).toBe(1);
		expect(result.cameras.length).toBe(2);
	});

	for (const site of valueSites()) {
		it(`${site.node}.${site.field}`, async () => {
			for (const token of [...NON_FINITE, ...EXTREME]) {
				const text = sceneWith(site, second(token));
				const result = await new X3DLoader().parse(text, '', 'values.x3d');
				expect(findNonFinite(result), `${site.field}=${token}`).toEqual([]);
				if (NON_FINITE.includes(token)) {
					// Reported with the file, line and column of the node, and the field.
					const warning = result.warnings.find((w) => w.field === site.field);
					expect(warning, `${site.field}=${token}`).toBeDefined();
					expect(String(warning)).toMatch(/^values\.x3d:\d+:\d+: /);
				}
			}
		});
	}
});
