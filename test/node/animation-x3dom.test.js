// X3DOM's interpolation field on interpolators: STEP holds each key value, CUBICSPLINE
// (glTF's in-tangent, value, out-tangent per key) uses the values between its tangents.
import { describe, expect, it } from 'vitest';
import { AnimationMixer } from 'three';
import { X3DLoader, playX3DAnimations } from '@pointprops/x3d-loader';

async function positionsAt(interpolator, times) {
	const text = `<X3D><Scene><Transform DEF='T'/><TimeSensor DEF='clock' cycleInterval='4'/>
${interpolator}
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
<ROUTE fromNode='P' fromField='value_changed' toNode='T' toField='set_translation'/></Scene></X3D>`;
	const result = await new X3DLoader().parse(text, '', 'anim.x3d');
	const target = result.scene.getObjectByName('T');
	const mixer = new AnimationMixer(result.scene);
	playX3DAnimations(mixer, result);
	const positions = times.map((time) => {
		mixer.setTime(time);
		return target.position.x;
	});
	return { positions, warnings: result.warnings.map((w) => w.message) };
}

describe("X3DOM's interpolation field", () => {
	it('LINEAR (the default) interpolates between keys', async () => {
		const { positions, warnings } = await positionsAt(
			`<PositionInterpolator DEF='P' key='0 0.5 1' keyValue='0 0 0 10 0 0 20 0 0'/>`,
			[0, 1, 3],
		);
		expect(positions.map((x) => +x.toFixed(6))).toEqual([0, 5, 15]);
		expect(warnings).toEqual([]);
	});

	it('STEP holds each key value until the next key', async () => {
		const { positions, warnings } = await positionsAt(
			`<PositionInterpolator DEF='P' interpolation='STEP' key='0 0.5 1' keyValue='0 0 0 10 0 0 20 0 0'/>`,
			[0, 1, 1.99, 2.01, 3],
		);
		expect(positions).toEqual([0, 0, 0, 10, 10]);
		expect(warnings).toEqual([]);
	});

	it('CUBICSPLINE reads the value of each (in-tangent, value, out-tangent), with a warning for the tangents', async () => {
		const { positions, warnings } = await positionsAt(
			`<PositionInterpolator DEF='P' interpolation='CUBICSPLINE' key='0 1' keyValue='9 9 9  0 0 0  9 9 9   9 9 9  20 0 0  9 9 9'/>`,
			[0, 2, 4],
		);
		expect(positions.map((x) => +x.toFixed(6))).toEqual([0, 10, 20]);
		expect(warnings).toEqual([
			'CUBICSPLINE: the tangents are not used; linear between the key values',
		]);
	});

	it('names an unknown interpolation and falls back to LINEAR', async () => {
		const { positions, warnings } = await positionsAt(
			`<PositionInterpolator DEF='P' interpolation='BOUNCY' key='0 1' keyValue='0 0 0 8 0 0'/>`,
			[2],
		);
		expect(positions).toEqual([4]);
		expect(warnings).toEqual(['unknown interpolation "BOUNCY"; LINEAR used']);
	});
});
