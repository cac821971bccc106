// Loads an X3D file by URL (textures, Inlines and buffers beside it) and renders it
// from its first Viewpoint.
import { X3DLoader, applyViewpointAspect } from '@pointprops/x3d-loader';
import { expose, getRenderer, readPixels } from '../../harness/page.js';

expose({
	async render(url, size) {
		const result = await new X3DLoader().loadAsync(url);
		const renderer = getRenderer({ width: size, height: size });
		renderer.setClearColor(0x000000, 1);
		const camera = result.cameras[0];
		applyViewpointAspect(camera, 1);
		renderer.render(result.scene, camera);
		return { image: readPixels(renderer), warnings: result.warnings.map(String) };
	},
});
