// Compiled by `pnpm typecheck` (tsc): the loader's declarations describe the API as the README uses it.
import { Camera, LoadingManager, PerspectiveCamera } from 'three';
import {
	X3DLOD,
	X3DLoader,
	X3DLoaderBase,
	groupingHandlers,
	shapeHandlers,
	renderingHandlers,
	type X3DResult,
} from '@pointprops/x3d-loader';
import { parseX3D, NodeRegistry, allNodeTypes, type X3DNode } from '@pointprops/x3d-loader/core';

async function loadExample(): Promise<X3DResult> {
	const loader = new X3DLoader(new LoadingManager()).setOptions({
		strict: false,
		pointLighting: 'sphere',
	});
	loader.setPath('models/').setResourcePath('models/').setCrossOrigin('anonymous');
	const result = await loader.loadAsync('scene.x3d');
	const camera: Camera = result.cameras[0] ?? new PerspectiveCamera();
	result.attachHeadlight(camera);
	for (const warning of result.warnings)
		console.warn(String(warning), warning.line, warning.column);
	const points: number = result.stats.points;
	void points;
	return result;
}

const minimal = new X3DLoaderBase().register(groupingHandlers, shapeHandlers, renderingHandlers);
const document = parseX3D('<X3D><Scene/></X3D>', {
	registry: new NodeRegistry(allNodeTypes),
	url: 'a.x3d',
});
const root: X3DNode = document.scenes[0].root;
void minimal;
void root;
export default loadExample;

// The colour model and X3D's LOD.
new X3DLoader().setOptions({ colorModel: 'linear' });
const lod: X3DLOD = new X3DLOD();
const level: number = lod.levelForDistance(3);
void level;
