// EyeDomeLighting as an EffectComposer pass that draws the scene itself (in
// place of a RenderPass): `composer.addPass(new EDLPass(scene, camera))`.
import { Pass } from 'three/addons/postprocessing/Pass.js';
import { EyeDomeLighting } from './EyeDomeLighting.js';

export class EDLPass extends Pass {
	/**
	 * @param {import('three').Scene} scene
	 * @param {import('three').Camera} camera
	 * @param {{ strength?: number, radius?: number, samples?: number }} [options]
	 */
	constructor(scene, camera, options = {}) {
		super();
		this.scene = scene;
		this.camera = camera;
		this.options = options;
		this.edl = null;
		this.needsSwap = true;
	}

	render(renderer, writeBuffer) {
		this.edl ??= new EyeDomeLighting(renderer, this.options);
		this.edl.render(this.scene, this.camera, this.renderToScreen ? null : writeBuffer);
	}

	dispose() {
		this.edl?.dispose();
	}
}
