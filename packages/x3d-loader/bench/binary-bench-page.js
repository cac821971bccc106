// Browser half of the BinaryGeometry bench: load from ArrayBuffers (THREE.Cache),
// then time the shader compile, the first render (which uploads) and the next.
import {
	BufferGeometry,
	Cache,
	Float32BufferAttribute,
	PerspectiveCamera,
	Points,
	PointsMaterial,
	Scene,
} from 'three';
import { X3DLoader } from '../src/index.js';
import { expose, getRenderer } from '../../../test/harness/page.js';
import { benchScene, cloudBuffers, fileNames } from './binary-bench-data.js';

const base = `${location.origin}/bench/`;
const median = (list) => list.slice().sort((a, b) => a - b)[Math.floor(list.length / 2)];

function camera() {
	const made = new PerspectiveCamera(60, 1, 1, 1e5);
	made.position.set(636590, 849216, 2000);
	made.lookAt(636590, 849216, 463);
	return made;
}

/** Compile, first render (uploads; one point drawn, so SwiftShader's rasterization is out), next render. */
function timeRenders(scene, drawn) {
	drawn.geometry.setDrawRange(0, 1);
	const renderer = getRenderer({ width: 64, height: 64 });
	const view = camera();
	const gl = renderer.getContext();
	const pixel = new Uint8Array(4);
	const timed = (draw) => {
		const start = performance.now();
		draw();
		gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); // waits for the frame
		return performance.now() - start;
	};
	const compileMs = timed(() => renderer.compile(scene, view));
	const firstRenderMs = timed(() => renderer.render(scene, view));
	const nextRenderMs = timed(() => renderer.render(scene, view));
	renderer.renderLists.dispose();
	return { compileMs, firstRenderMs, nextRenderMs };
}

expose({
	async binary({ points, runs, padded }) {
		const { coord, color } = cloudBuffers(points, padded);
		const [coordName, colorName] = fileNames(padded);
		Cache.enabled = true;
		Cache.add(`file:${base}${coordName}`, coord);
		Cache.add(`file:${base}${colorName}`, color);
		const times = [];
		let result;
		for (let run = 0; run < runs; run++) {
			const start = performance.now();
			result = await new X3DLoader().parse(benchScene(points, padded), base, `${base}cloud.x3d`);
			times.push(performance.now() - start);
		}
		Cache.clear();
		let cloud;
		result.scene.traverse((o) => o.isPoints && (cloud = o));
		const renders = timeRenders(result.scene, cloud);
		const position = cloud.geometry.attributes.position;
		const released = (position.data ?? position).array === null;
		cloud.geometry.dispose();
		return {
			loadMs: median(times.slice(1)),
			coldLoadMs: times[0],
			...renders,
			gpuBytes: result.stats.gpuBytes,
			released,
		};
	},

	/** three.js's usual way for comparison: Float32 positions (relative to a centre) and colours, 24 bytes a point. */
	float32({ points }) {
		const geometry = new BufferGeometry();
		const positions = new Float32Array(points * 3);
		for (let i = 0; i < positions.length; i++) positions[i] = (i % 997) * 0.5;
		geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
		geometry.setAttribute(
			'color',
			new Float32BufferAttribute(new Float32Array(points * 3).fill(0.5), 3),
		);
		const cloud = new Points(
			geometry,
			new PointsMaterial({ vertexColors: true, size: 1, sizeAttenuation: false }),
		);
		cloud.position.set(636590, 849216, 463);
		cloud.frustumCulled = false;
		const scene = new Scene().add(cloud);
		const renders = timeRenders(scene, cloud);
		geometry.dispose();
		return { ...renders, gpuBytes: positions.byteLength * 2 };
	},
});
