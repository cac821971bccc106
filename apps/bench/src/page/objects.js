// three.js objects the baselines build themselves: the point geometries, the
// camera rig with the animation of Listing 3.3, and directional lights. They
// follow the loader's conventions (ARCHITECTURE.md, docs/design.md §2), so that the
// baselines draw the sweep's points along its path (test/browser/bench-page.test.js
// checks the frames are equal).
import {
	AnimationClip,
	BufferAttribute,
	BufferGeometry,
	Color,
	DirectionalLight,
	Float32BufferAttribute,
	Group,
	Matrix4,
	PerspectiveCamera,
	Quaternion,
	QuaternionKeyframeTrack,
	SRGBColorSpace,
	Vector3,
	VectorKeyframeTrack,
} from 'three';

const INT16_PRECISION = 32767;

export async function fetchBinary(url, Type) {
	const response = await fetch(url);
	if (!response.ok) throw new Error(`bench: ${url}: HTTP ${response.status}`);
	return new Type(await response.arrayBuffer());
}

/**
 * BinaryGeometry's data as the GPU gets it from the loader: normalized Int16
 * positions and Uint8 sRGB colours, 9 bytes a point; the decode is the matrix.
 */
export function quantizedPoints(codes, colors, box) {
	const geometry = new BufferGeometry();
	geometry.setAttribute('position', new BufferAttribute(codes, 3, true));
	geometry.setAttribute('color', new BufferAttribute(colors, 3, true));
	// v / 32767 arrives in [−0.5, 0.5]; scaled by size and moved to the centre.
	const matrix = new Matrix4()
		.makeScale(...box.size)
		.premultiply(new Matrix4().makeTranslation(...box.center));
	return { geometry, matrix, colorSpace: 'srgb' };
}

/** The same points as three.js apps hold them: Float32 positions and linear Float32 colours. */
export function float32Points(codes, colors, box) {
	const positions = new Float32Array(codes.length);
	for (let i = 0; i < codes.length; i++) {
		const k = i % 3;
		positions[i] = box.center[k] + (box.size[k] * codes[i]) / INT16_PRECISION;
	}
	const toLinear = Float32Array.from(
		{ length: 256 },
		(_, v) => new Color().setRGB(v / 255, 0, 0, SRGBColorSpace).r,
	);
	const linear = Float32Array.from(colors, (byte) => toLinear[byte]);
	const geometry = new BufferGeometry();
	geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
	geometry.setAttribute('color', new Float32BufferAttribute(linear, 3));
	return { geometry, matrix: new Matrix4(), colorSpace: 'linear' };
}

/**
 * Listing 3.3 in three.js: a Viewpoint (fieldOfView π/4 on the smaller side) in a
 * Transform whose translation runs 0 → travel over cycleInterval.
 * @returns {{ rig: Group, camera: PerspectiveCamera, clip: AnimationClip }}
 */
export function cameraRig(path, aspect) {
	const rig = new Group();
	rig.name = 'vp0Trans';
	const fov = aspect >= 1 ? 45 : (2 * Math.atan(Math.tan(Math.PI / 8) / aspect) * 180) / Math.PI;
	const camera = new PerspectiveCamera(fov, aspect, 0.1, 5000);
	camera.position.fromArray(path.position);
	const [x, y, z, angle] = path.orientation;
	camera.quaternion.setFromAxisAngle(new Vector3(x, y, z).normalize(), angle);
	rig.add(camera);
	const identity = new Quaternion().toArray();
	const clip = new AnimationClip('time', path.cycleInterval, [
		new VectorKeyframeTrack(
			'vp0Trans.position',
			[0, path.cycleInterval],
			[0, 0, 0, ...path.travel],
		),
		new QuaternionKeyframeTrack(
			'vp0Trans.quaternion',
			[0, path.cycleInterval],
			[...identity, ...identity],
		),
	]);
	return { rig, camera, clip };
}

/** `count` directional lights of X3D intensity 1/count in total (three.js units: ×π), around `direction`. */
export function directionalLights(direction, count) {
	const base = new Vector3(...direction).normalize();
	const side = new Vector3(0, 0, 1).cross(base).normalize();
	return Array.from({ length: count }, (_, i) => {
		const light = new DirectionalLight(0xffffff, Math.PI / count);
		// Spread the lights by up to 20° so they are not one light counted n times.
		const tilted = base.clone().applyAxisAngle(side, ((i - (count - 1) / 2) * Math.PI) / 18);
		// three.js lights shine from position towards target; X3D's direction is the travel.
		light.position.copy(tilted).multiplyScalar(-1);
		light.target.position.set(0, 0, 0);
		return light;
	});
}
