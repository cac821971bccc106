// Viewpoint, OrthoViewpoint and NavigationInfo → cameras and navigation settings
// (19775-1, 23.4): pose, X3D's smaller-side fieldOfView, order, clipping.
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { X3DLoader, applyViewpointAspect } from '@pointprops/x3d-loader';

const load = (body, url = 'viewpoints.x3d') =>
	new X3DLoader().parse(`<X3D version='4.0'><Scene>${body}</Scene></X3D>`, '', url);

/** Rodrigues' rotation of v about the unit axis of [x, y, z, angle], in float64. */
function rotate([x, y, z, angle], v) {
	const n = Math.hypot(x, y, z);
	const k = [x / n, y / n, z / n];
	const c = Math.cos(angle);
	const s = Math.sin(angle);
	const dot = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
	const cross = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
	return [0, 1, 2].map((i) => v[i] * c + cross[i] * s + k[i] * dot * (1 - c));
}

const degrees = (radians) => (radians * 180) / Math.PI;

describe('Viewpoint', () => {
	it('defaults to a camera at 0 0 10 looking down −Z with a 45° field of view', async () => {
		const { cameras, warnings } = await load('<Viewpoint/>');
		expect(warnings).toEqual([]);
		const [camera] = cameras;
		expect(camera.isPerspectiveCamera).toBe(true);
		expect(camera.position.toArray()).toEqual([0, 0, 10]);
		camera.updateMatrixWorld();
		const view = new Vector3(0, 0, -1).transformDirection(camera.matrixWorld);
		expect(view.toArray().map((v) => (Math.abs(v) < 1e-12 ? 0 : v))).toEqual([0, 0, -1]);
		expect(camera.fov).toBeCloseTo(45, 10);
		expect(camera.aspect).toBe(1);
		expect(camera.userData.x3d.fieldOfView).toBeCloseTo(Math.PI / 4, 12);
	});

	it('looks along the orientation-rotated −Z and up the rotated +Y, inside its parent Transform', async () => {
		const orientation = [0.36959, 0.57356, 0.73105, 2.35696];
		const rotation = [1, 0, 0, Math.PI / 2];
		const { cameras } = await load(
			`<Transform translation='1 2 3' rotation='${rotation.join(' ')}'>
				<Viewpoint DEF='vp' position='387.5 357.91 20.45' orientation='${orientation.join(' ')}'/>
			</Transform>`,
		);
		const camera = cameras[0];
		camera.updateMatrixWorld(true);
		const view = new Vector3(0, 0, -1).transformDirection(camera.matrixWorld).toArray();
		const up = new Vector3(0, 1, 0).transformDirection(camera.matrixWorld).toArray();
		const expectedView = rotate(rotation, rotate(orientation, [0, 0, -1]));
		const expectedUp = rotate(rotation, rotate(orientation, [0, 1, 0]));
		for (let i = 0; i < 3; i++) {
			expect(view[i]).toBeCloseTo(expectedView[i], 6);
			expect(up[i]).toBeCloseTo(expectedUp[i], 6);
		}
		const position = camera.getWorldPosition(new Vector3()).toArray();
		const expectedPosition = rotate(rotation, [387.5, 357.91, 20.45]).map(
			(v, i) => v + [1, 2, 3][i],
		);
		for (let i = 0; i < 3; i++) expect(position[i]).toBeCloseTo(expectedPosition[i], 3);
	});

	it('spans fieldOfView across the smaller side of landscape and portrait viewports', async () => {
		const fieldOfView = 0.9;
		const { cameras } = await load(`<Viewpoint fieldOfView='${fieldOfView}'/>`);
		const camera = cameras[0];
		applyViewpointAspect(camera, 16 / 9);
		expect(camera.aspect).toBeCloseTo(16 / 9, 12);
		expect(camera.fov).toBeCloseTo(degrees(fieldOfView), 10); // the height is the smaller side
		applyViewpointAspect(camera, 9 / 16);
		// The width is the smaller side: tan(horizontal / 2) = aspect · tan(vertical / 2).
		const horizontal = 2 * Math.atan((9 / 16) * Math.tan((camera.fov * Math.PI) / 360));
		expect(horizontal).toBeCloseTo(fieldOfView, 10);
		expect(camera.fov).toBeGreaterThan(degrees(fieldOfView));
		// The projection follows: for aspect 9/16 the x scale is 1 / tan(fieldOfView / 2).
		expect(camera.projectionMatrix.elements[0]).toBeCloseTo(1 / Math.tan(fieldOfView / 2), 10);
	});

	it('warns for a fieldOfView outside (0, π) and uses π/4', async () => {
		const { cameras, warnings } = await load(`<Viewpoint fieldOfView='4'/>`);
		expect(cameras[0].fov).toBeCloseTo(45, 10);
		expect(warnings.map(String)).toEqual([
			expect.stringMatching(
				/viewpoints\.x3d:1:\d+: Viewpoint.* field fieldOfView: 4 is outside \(0,π\); the default 0\.785\d+ is used/,
			),
		]);
	});

	it('lists cameras in file order, named by DEF, with description and fields in userData', async () => {
		const { cameras } = await load(
			`<Group><Viewpoint DEF='first' description='Entrance'/></Group>
			<OrthoViewpoint DEF='second' centerOfRotation='1 2 3'/>
			<Viewpoint DEF='third' jump='false'/>`,
		);
		expect(cameras.map((camera) => camera.name)).toEqual(['first', 'second', 'third']);
		expect(cameras[0].userData.x3d).toMatchObject({
			type: 'Viewpoint',
			def: 'first',
			description: 'Entrance',
		});
		expect(cameras[1].userData.x3d.centerOfRotation).toEqual([1, 2, 3]);
		expect(cameras[2].userData.x3d.jump).toBe(false);
	});

	it('keeps nearDistance and farDistance; −1 chooses them from the scene', async () => {
		const { cameras } = await load(
			`<Viewpoint DEF='fixed' nearDistance='0.5' farDistance='50'/>
			<Viewpoint DEF='auto' position='0 0 30'/>
			<Shape><PointSet><Coordinate point='-10 -10 -10 10 10 10'/></PointSet></Shape>`,
		);
		expect([cameras[0].near, cameras[0].far]).toEqual([0.5, 50]);
		// Bounding sphere: centre 0, radius 10·√3; far = 2·(30 + 10·√3); near = avatarSize[0] / 2.
		expect(cameras[1].far).toBeCloseTo(2 * (30 + 10 * Math.sqrt(3)), 4);
		expect(cameras[1].near).toBe(0.125);
		expect(cameras[1].projectionMatrix.elements[10]).toBeCloseTo(
			-(cameras[1].far + 0.125) / (cameras[1].far - 0.125),
			10,
		);
	});

	it('takes the far distance from NavigationInfo visibilityLimit and the near one from avatarSize', async () => {
		const { cameras } = await load(
			`<NavigationInfo avatarSize='0.5 1.6 0.75' visibilityLimit='300'/><Viewpoint/>
			<Viewpoint><NavigationInfo containerField='navigationInfo' avatarSize='20' visibilityLimit='100'/></Viewpoint>`,
		);
		expect([cameras[0].near, cameras[0].far]).toEqual([0.25, 300]);
		// A Viewpoint's own NavigationInfo (X3D 4) wins; near is capped at far / 100.
		expect([cameras[1].near, cameras[1].far]).toEqual([1, 100]);
	});
});

describe('OrthoViewpoint', () => {
	it('spans fieldOfView (minX minY maxX maxY) across the smaller viewport side', async () => {
		const { cameras, warnings } = await load(
			`<OrthoViewpoint fieldOfView='-2 -1 2 3' position='1 1 5'/>`,
		);
		expect(warnings).toEqual([]);
		const camera = cameras[0];
		expect(camera.isOrthographicCamera).toBe(true);
		applyViewpointAspect(camera, 2); // landscape: the height spans minY..maxY
		expect([camera.left, camera.right, camera.bottom, camera.top]).toEqual([-4, 4, -1, 3]);
		applyViewpointAspect(camera, 0.5); // portrait: the width spans minX..maxX
		expect([camera.left, camera.right, camera.bottom, camera.top]).toEqual([-2, 2, -3, 5]);
		expect(camera.position.toArray()).toEqual([1, 1, 5]);
	});
});

describe('NavigationInfo', () => {
	it('gives X3D defaults: headlight on, EXAMINE ANY, speed 1', async () => {
		const result = await load('<NavigationInfo/>');
		expect(result.navigationInfo).toMatchObject({
			headlight: true,
			type: ['EXAMINE', 'ANY'],
			speed: 1,
			avatarSize: [0.25, 1.6, 0.75].map((v) => Math.fround(v)),
			visibilityLimit: 0,
			transitionType: ['LINEAR'],
			transitionTime: 1,
		});
	});

	it('uses the first NavigationInfo; headlight FALSE turns attachHeadlight off', async () => {
		const result = await load(
			`<NavigationInfo headlight='false' type='"WALK"' speed='3'/><NavigationInfo headlight='true'/>`,
		);
		expect(result.navigationInfo).toMatchObject({ headlight: false, type: ['WALK'], speed: 3 });
		expect(result.attachHeadlight(new PerspectiveCamera())).toBe(null);
	});
});
