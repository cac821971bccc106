// Loads X3D text with the X3DLoader and renders it from its first Viewpoint,
// still or at times of its animations (an AnimationMixer driven to each time).
import { AnimationMixer, Scene } from 'three';
import { X3DLoader, applyViewpointAspect, playX3DAnimations } from '@pointprops/x3d-loader';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

async function load(text, size, options = {}) {
	const result = await new X3DLoader().setOptions(options).parse(text, '', 'scene.x3d');
	const renderer = getRenderer({ width: size, height: size });
	renderer.setClearColor(0x000000, 1);
	const camera = result.cameras[0];
	applyViewpointAspect(camera, 1);
	return { result, renderer, camera };
}

expose({
	/** One frame; returns the pixels and the load's warnings. outputColorSpace: the renderer's, for this frame. */
	async renderStill(text, { size = 64, options, outputColorSpace } = {}) {
		const { result, renderer, camera } = await load(text, size, options);
		const output = renderer.outputColorSpace;
		if (outputColorSpace) renderer.outputColorSpace = outputColorSpace;
		try {
			renderer.render(result.scene, camera);
		} finally {
			renderer.outputColorSpace = output;
		}
		return { image: readPixels(renderer), warnings: result.warnings.map(String) };
	},

	/** The README's usage: the loaded scene added to the app's own Scene, which is rendered. */
	async renderInAppScene(text, { size = 16 } = {}) {
		const { result, renderer, camera } = await load(text, size);
		const scene = new Scene();
		scene.add(result.scene);
		result.attachHeadlight(camera);
		renderer.render(scene, camera);
		return { image: readPixels(renderer), warnings: result.warnings.map(String) };
	},

	/** One frame with the first Background as scene.background (its texture, else its colour). */
	async renderBackground(text, { size = 16 } = {}) {
		const { result, renderer, camera } = await load(text, size);
		const background = result.background;
		result.scene.background = background.texture ?? background.color;
		renderer.render(result.scene, camera);
		return {
			image: readPixels(renderer),
			warnings: result.warnings.map(String),
			texture: background.texture?.constructor.name ?? null,
		};
	},

	/** A frame at each of `times` (seconds, increasing) of the scene's animations, all playing. */
	async renderAnimated(text, times, { size = 64 } = {}) {
		const { result, renderer, camera } = await load(text, size);
		const mixer = new AnimationMixer(result.scene);
		playX3DAnimations(mixer, result);
		const images = [];
		for (const time of times) {
			mixer.update(time - mixer.time);
			renderer.render(result.scene, camera);
			images.push(readPixels(renderer));
		}
		return { images, warnings: result.warnings.map(String), clips: result.animations.length };
	},
});
