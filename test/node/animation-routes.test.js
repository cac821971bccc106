// TimeSensor + interpolators + ROUTE → AnimationClips (19775-1, 8 and 19): the
// thesis's camera flight (Listing 3.3) played by an AnimationMixer, keys → times,
// quaternions, targets, USE copies, morph targets, and the routes left out.
import { describe, expect, it } from 'vitest';
import { AnimationMixer, LoopOnce, LoopRepeat, Quaternion, Vector3 } from 'three';
import { X3DLoader, playX3DAnimations } from '@pointprops/x3d-loader';

const load = (body, url = 'animation.x3d') =>
	new X3DLoader().parse(`<X3D version='4.0'><Scene>${body}</Scene></X3D>`, '', url);

/** Advances the mixer to time t (seconds since play; t never decreases) and updates world matrices. */
function seek(mixer, scene, t) {
	mixer.update(t - mixer.time);
	scene.updateMatrixWorld(true);
}

// The thesis's scene (Listing 3.3), as X3DOM HTML writes it: lower-case element names.
const THESIS = `
	<transform DEF="vp0Trans" id="vp0Trans">
		<Viewpoint DEF="vp0" id='vp0' position="387.5 357.91 20.45"
			orientation="0.36959 0.57356 0.73105 2.35696" description="perspective"></Viewpoint>
	</transform>
	<timeSensor DEF="time" id="time" cycleInterval="10" loop="false" enabled="false"></timeSensor>
	<PositionInterpolator DEF="trans" id="trans" key="0 1" keyValue="0 0 0 -352.4 -454.98 -9.74"></PositionInterpolator>
	<OrientationInterpolator DEF="rotate" id="rotate" key="0 1" keyValue="0 0 1 0 0 0 1 0"></OrientationInterpolator>
	<Route id="rt1" fromNode="time" fromField ="fraction_changed" toNode="trans" toField="set_fraction"></Route>
	<Route id="rt2" fromNode="trans" fromField ="value_changed" toNode="vp0Trans" toField="translation"></Route>
	<Route id="rr1" fromNode="time" fromField ="fraction_changed" toNode="rotate" toField="set_fraction"></Route>
	<Route id="rr2" fromNode="rotate" fromField ="value_changed" toNode="vp0Trans" toField="rotation"></Route>`;

describe('the thesis camera flight (Listing 3.3)', () => {
	it('moves the camera along translation·fraction + position over 10 s, once', async () => {
		const result = await load(THESIS, 'thesis.html');
		expect(result.warnings).toEqual([]);
		expect(result.animations.length).toBe(1);
		const [clip] = result.animations;
		expect(clip.name).toBe('time');
		expect(clip.duration).toBe(10);
		expect(clip.userData).toMatchObject({
			loop: false,
			enabled: false,
			startTime: 0,
			cycleInterval: 10,
		});
		const mixer = new AnimationMixer(result.scene);
		const [action] = playX3DAnimations(mixer, result);
		expect(action.loop).toBe(LoopOnce);
		expect(action.clampWhenFinished).toBe(true);
		const camera = result.cameras[0];
		expect(camera.name).toBe('vp0');
		const translation = [-352.4, -454.98, -9.74];
		const position = [387.5, 357.91, 20.45];
		for (const t of [0, 2.5, 5, 10, 12]) {
			seek(mixer, result.scene, t);
			const fraction = Math.min(t / 10, 1);
			const expected = position.map((p, i) => p + translation[i] * fraction);
			const got = camera.getWorldPosition(new Vector3()).toArray();
			for (let i = 0; i < 3; i++) expect(Math.abs(got[i] - expected[i])).toBeLessThan(1e-3);
		}
		// The OrientationInterpolator holds the identity: the view stays the Viewpoint's.
		const view = new Vector3(0, 0, -1).transformDirection(camera.matrixWorld);
		const expectedView = new Vector3(0, 0, -1).applyQuaternion(
			new Quaternion().setFromAxisAngle(
				new Vector3(0.36959, 0.57356, 0.73105).normalize(),
				2.35696,
			),
		);
		expect(view.distanceTo(expectedView)).toBeLessThan(1e-6);
	});
});

describe('key frames', () => {
	it('turn keys into times key·cycleInterval, and keep keys outside 0..1', async () => {
		const { animations, scene } = await load(
			`<Transform DEF='T'/><TimeSensor DEF='clock' cycleInterval='4' loop='true'/>
			<ScalarInterpolator DEF='s'/>
			<PositionInterpolator DEF='p' key='-0.5 0.25 0.75 1.5' keyValue='0 0 0 1 0 0 1 1 0 1 1 1'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
			<ROUTE fromNode='p' fromField='value_changed' toNode='T' toField='set_translation'/>`,
		);
		const [track] = animations[0].tracks;
		expect(Array.from(track.times)).toEqual([-2, 1, 3, 6]);
		expect(track.name).toBe(`${scene.getObjectByName('T').uuid}.position`);
		const mixer = new AnimationMixer(scene);
		const [action] = playX3DAnimations(mixer, animations);
		expect(action.loop).toBe(LoopRepeat);
		seek(mixer, scene, 0); // fraction 0 lies between keys −0.5 and 0.25: (0 0 0)…(1 0 0) at 2/3
		expect(scene.getObjectByName('T').position.x).toBeCloseTo(2 / 3, 6);
		seek(mixer, scene, 4 + 2); // loops: fraction 0.5 halfway between keys 0.25 and 0.75
		expect(scene.getObjectByName('T').position.toArray()).toEqual([1, 0.5, 0]);
	});

	it('warns for decreasing keys and sorts them with their values', async () => {
		const { animations, warnings } = await load(
			`<Transform DEF='T'/><TimeSensor DEF='clock'/>
			<PositionInterpolator DEF='p' key='0 1 0.5' keyValue='0 0 0 1 1 1 2 2 2'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
			<ROUTE fromNode='p' fromField='value_changed' toNode='T' toField='translation'/>`,
		);
		const [track] = animations[0].tracks;
		expect(Array.from(track.times)).toEqual([0, 0.5, 1]);
		expect(Array.from(track.values)).toEqual([0, 0, 0, 2, 2, 2, 1, 1, 1]);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/animation\.x3d:2:\d+: PositionInterpolator "p".* field key: keys must not decrease/,
			),
		]);
	});

	it('warns when key and keyValue counts differ and uses the shorter', async () => {
		const { animations, warnings } = await load(
			`<Transform DEF='T'/><TimeSensor DEF='clock'/>
			<PositionInterpolator DEF='p' key='0 0.5 1' keyValue='0 0 0 1 1 1'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
			<ROUTE fromNode='p' fromField='value_changed' toNode='T' toField='translation'/>`,
		);
		expect(Array.from(animations[0].tracks[0].times)).toEqual([0, 0.5]);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/field keyValue: 3 keys and 2 key values; the first 2 of each are used/,
			),
		]);
	});

	it('turns axis-angle key values into quaternions on one hemisphere', async () => {
		const rotations = [
			[0, 1, 0, 0],
			[0, 1, 0, 3],
			[0, -1, 0, 3], // the same turn as 0 1 0 −3: nearer to the previous than its first quaternion
			[1, 1, 0, 1],
		];
		const { animations } = await load(
			`<Transform DEF='T'/><TimeSensor DEF='clock'/>
			<OrientationInterpolator DEF='r' key='0 0.3 0.6 1' keyValue='${rotations.flat().join(' ')}'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='r' toField='set_fraction'/>
			<ROUTE fromNode='r' fromField='value_changed' toNode='T' toField='rotation'/>`,
		);
		const values = animations[0].tracks[0].values;
		let previous = null;
		rotations.forEach(([x, y, z, angle], i) => {
			const n = Math.hypot(x, y, z);
			const s = Math.sin(angle / 2);
			let q = [(x / n) * s, (y / n) * s, (z / n) * s, Math.cos(angle / 2)];
			const got = Array.from(values.subarray(i * 4, i * 4 + 4));
			if (previous && q.reduce((sum, v, j) => sum + v * previous[j], 0) < 0) q = q.map((v) => -v);
			for (let j = 0; j < 4; j++) expect(got[j]).toBeCloseTo(q[j], 6);
			previous = q;
		});
		// The short way from 0 1 0 3 to 0 −1 0 3 passes through 0 1 0 π, not back through 0.
		const got = Array.from(values.subarray(4, 12));
		expect(got[1] * got[5] + got[3] * got[7]).toBeGreaterThan(0);
	});
});

describe('targets', () => {
	it('makes one track per USE of the target, named by uuid', async () => {
		const { animations, scene } = await load(
			`<Transform DEF='T'><Transform DEF='inner'/></Transform>
			<Transform translation='5 0 0'><Transform USE='T'/></Transform>
			<Group USE='T'/>
			<TimeSensor DEF='clock'/>
			<PositionInterpolator DEF='p' key='0 1' keyValue='0 0 0 0 2 0'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
			<ROUTE fromNode='p' fromField='value_changed' toNode='inner' toField='translation'/>`,
		);
		const inners = [];
		scene.traverse((object) => object.name === 'inner' && inners.push(object));
		expect(inners.length).toBe(3);
		expect(animations[0].tracks.map((track) => track.name).sort()).toEqual(
			inners.map((object) => `${object.uuid}.position`).sort(),
		);
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, animations);
		seek(mixer, scene, 0.5);
		for (const inner of inners) expect(inner.position.y).toBeCloseTo(1, 6);
	});

	it('rotates the pivot group of a Transform with a centre', async () => {
		const { animations, scene } = await load(
			`<Transform DEF='T' center='1 0 0'><Transform DEF='child' translation='2 0 0'/></Transform>
			<TimeSensor DEF='clock'/>
			<OrientationInterpolator DEF='r' key='0 1' keyValue='0 0 1 0 0 0 1 2'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='r' toField='set_fraction'/>
			<ROUTE fromNode='r' fromField='value_changed' toNode='T' toField='rotation'/>`,
		);
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, animations);
		seek(mixer, scene, 0.5); // 1 rad about +Z around the centre 1 0 0: child origin 2 0 0 → C + R·(1 0 0)
		const child = scene.getObjectByName('child').getWorldPosition(new Vector3());
		expect(child.x).toBeCloseTo(1 + Math.cos(1), 6);
		expect(child.y).toBeCloseTo(Math.sin(1), 6);
	});

	it('animates a Material colour and transparency, a light intensity and a Viewpoint', async () => {
		const { animations, scene, lights, cameras } = await load(
			`<Shape><Appearance><Material DEF='m' diffuseColor='1 0 0'/></Appearance>
				<PointSet><Coordinate point='0 0 0'/><Normal vector='0 0 1'/></PointSet></Shape>
			<DirectionalLight DEF='sun'/><Viewpoint DEF='vp'/>
			<TimeSensor DEF='clock' cycleInterval='2'/>
			<ColorInterpolator DEF='c' key='0 1' keyValue='0.5 0.5 0.5 0.5 0.5 0.5'/>
			<ScalarInterpolator DEF='s' key='0 1' keyValue='0 0.5'/>
			<PositionInterpolator DEF='p' key='0 1' keyValue='0 0 10 0 0 20'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='c' toField='set_fraction'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='s' toField='set_fraction'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
			<ROUTE fromNode='c' fromField='value_changed' toNode='m' toField='set_emissiveColor'/>
			<ROUTE fromNode='s' fromField='value_changed' toNode='m' toField='transparency'/>
			<ROUTE fromNode='s' fromField='value_changed' toNode='sun' toField='intensity'/>
			<ROUTE fromNode='p' fromField='value_changed' toNode='vp' toField='position'/>`,
		);
		let points;
		scene.traverse((object) => object.isPoints && (points = object));
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, animations);
		seek(mixer, scene, 1);
		expect(points.material.transparent).toBe(true);
		expect(points.material.opacity).toBeCloseTo(0.75, 6);
		const emissive = points.material.emissive ?? points.material.color;
		// The default colour model keeps the material in sRGB: the interpolated value as it is.
		expect(emissive.r).toBeCloseTo(0.5, 6);
		expect(lights[0].intensity).toBeCloseTo(0.25 * Math.PI, 6);
		expect(cameras[0].position.z).toBeCloseTo(15, 6);
	});

	it('interpolates ColorInterpolator in HSV, as X3D says', async () => {
		const { animations, scene } = await load(
			`<Shape><Appearance><Material DEF='m'/></Appearance>
				<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>
			<TimeSensor DEF='clock'/>
			<ColorInterpolator DEF='c' key='0 1' keyValue='1 0 0 0 0 1'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='c' toField='set_fraction'/>
			<ROUTE fromNode='c' fromField='value_changed' toNode='m' toField='emissiveColor'/>`,
		);
		let points;
		scene.traverse((object) => object.isPoints && (points = object));
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, animations);
		seek(mixer, scene, 0.5);
		// Red (hue 0) to blue (hue 240°) the short way passes magenta (300°) at the middle: 1 0 1.
		const color = points.material.emissive ?? points.material.color;
		expect(color.r).toBeCloseTo(1, 6);
		expect(color.g).toBeCloseTo(0, 6);
		expect(color.b).toBeCloseTo(1, 6);
	});

	it('morphs the geometry of a Coordinate that a CoordinateInterpolator animates', async () => {
		const { animations, scene, warnings } = await load(
			`<Shape><PointSet><Coordinate DEF='pts' point='0 0 0 1 0 0'/></PointSet></Shape>
			<TimeSensor DEF='clock' cycleInterval='2'/>
			<CoordinateInterpolator DEF='ci' key='0 0.5 1' keyValue='0 0 0 1 0 0  0 2 0 1 2 0  0 2 4 1 2 4'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='ci' toField='set_fraction'/>
			<ROUTE fromNode='ci' fromField='value_changed' toNode='pts' toField='point'/>`,
		);
		expect(warnings).toEqual([]);
		let points;
		scene.traverse((object) => object.isPoints && (points = object));
		const targets = points.geometry.morphAttributes.position;
		expect(targets.length).toBe(3);
		expect(Array.from(targets[2].array)).toEqual([0, 2, 4, 1, 2, 4]);
		const mixer = new AnimationMixer(scene);
		playX3DAnimations(mixer, animations);
		seek(mixer, scene, 1.5); // fraction 0.75: halfway from key 0.5 to key 1
		expect(Array.from(points.morphTargetInfluences)).toEqual([0, 0.5, 0.5]);
		// What the vertex shader computes for absolute targets: Σ influence_i · target_i.
		const x = targets.reduce(
			(sum, target, i) => sum + points.morphTargetInfluences[i] * target.getZ(1),
			0,
		);
		expect(x).toBeCloseTo(2, 6);
	});
});

describe('list interpolators', () => {
	it('morph the normals of a Normal that a NormalInterpolator animates', async () => {
		const { animations, scene, warnings } = await load(
			`<Shape><PointSet><Coordinate point='0 0 0'/><Normal DEF='n' vector='0 0 1'/></PointSet></Shape>
			<TimeSensor DEF='clock'/>
			<NormalInterpolator DEF='ni' key='0 1' keyValue='0 0 1 1 0 0'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='ni' toField='set_fraction'/>
			<ROUTE fromNode='ni' fromField='value_changed' toNode='n' toField='vector'/>`,
		);
		expect(warnings).toEqual([]);
		let points;
		scene.traverse((object) => object.isPoints && (points = object));
		const targets = points.geometry.morphAttributes.normal;
		expect(targets.map((target) => Array.from(target.array))).toEqual([
			[0, 0, 1],
			[1, 0, 0],
		]);
		expect(points.geometry.morphAttributes.position).toBe(undefined);
		expect(animations[0].tracks.map((track) => track.name)).toEqual([
			`${points.uuid}.morphTargetInfluences[0]`,
			`${points.uuid}.morphTargetInfluences[1]`,
		]);
	});

	it('warn when the key lists do not fit the geometry', async () => {
		const { animations, warnings } = await load(
			`<Shape><PointSet><Coordinate DEF='pts' point='0 0 0 1 0 0'/></PointSet></Shape>
			<TimeSensor DEF='clock'/>
			<CoordinateInterpolator DEF='ci' key='0 1' keyValue='0 0 0 1 1 1 2 2 2'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='ci' toField='set_fraction'/>
			<ROUTE fromNode='ci' fromField='value_changed' toNode='pts' toField='point'/>`,
		);
		expect(animations).toEqual([]);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/CoordinateInterpolator "ci".* field keyValue: 3 key values are not the same number for each of the 2 keys; 1 per key used/,
			),
			expect.stringMatching(
				/ROUTE ci\.value_changed TO pts\.point: PointSet: key 0 gives 1 positions for 2; not animated/,
			),
		]);
	});
});

describe('routes that are not animations', () => {
	it('warn, naming the ROUTE and where it is', async () => {
		const { warnings, animations } = await load(
			`<Switch DEF='sw'/><TouchSensor DEF='touch'/><Transform DEF='T'/>
<TimeSensor DEF='clock'/><PositionInterpolator DEF='p' key='0 1' keyValue='0 0 0 1 1 1'/>
<ScalarInterpolator DEF='lonely' key='0 1' keyValue='0 1'/>
<ROUTE fromNode='touch' fromField='touchTime' toNode='clock' toField='startTime'/>
<ROUTE fromNode='clock' fromField='isActive' toNode='sw' toField='whichChoice'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>
<ROUTE fromNode='p' fromField='value_changed' toNode='T' toField='center'/>
<ROUTE fromNode='lonely' fromField='value_changed' toNode='T' toField='scale'/>
<ROUTE fromNode='p' fromField='value_changed' toNode='nobody' toField='translation'/>`,
		);
		const routeWarnings = warnings.map(String).filter((message) => message.includes('ROUTE'));
		expect(routeWarnings).toEqual([
			expect.stringMatching(
				/animation\.x3d:4:1: ROUTE touch\.touchTime TO clock\.startTime: TouchSensor is not executed/,
			),
			expect.stringMatching(
				/:5:1: ROUTE clock\.isActive TO sw\.whichChoice: TimeSensor\.isActive is not turned into an animation/,
			),
			expect.stringMatching(
				/:9:1: ROUTE p\.value_changed TO nobody\.translation: no node is DEF'd "nobody"/,
			),
			expect.stringMatching(
				/:7:1: ROUTE p\.value_changed TO T\.center: Transform\.center is not animated/,
			),
			expect.stringMatching(
				/:8:1: ROUTE lonely\.value_changed TO T\.scale: ScalarInterpolator "lonely" is not driven by a TimeSensor/,
			),
		]);
		expect(animations).toEqual([]);
	});

	it('warns when the interpolator and the field have different types', async () => {
		const { warnings } = await load(
			`<Transform DEF='T'/><TimeSensor DEF='clock'/><ScalarInterpolator DEF='s' key='0 1' keyValue='0 1'/>
			<ROUTE fromNode='clock' fromField='fraction_changed' toNode='s' toField='set_fraction'/>
			<ROUTE fromNode='s' fromField='value_changed' toNode='T' toField='translation'/>`,
		);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/ROUTE s\.value_changed TO T\.translation: ScalarInterpolator gives SFFloat, Transform\.translation is SFVec3f/,
			),
		]);
	});
});
