// Compiled by `pnpm typecheck` (tsc): the loader's declarations describe the API as the README uses it.
import { Camera, LoadingManager, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import {
	X3DLOD,
	X3DLoader,
	X3DLoaderBase,
	groupingHandlers,
	shapeHandlers,
	renderingHandlers,
	type X3DResult,
	type StreamingPointCloud,
	type StreamingPointCloudStats,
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
	const scene: Scene = result.applyEnvironment(new Scene());
	void scene;
	for (const warning of result.warnings)
		console.warn(String(warning), warning.line, warning.column);
	const points: number = result.stats.points;
	void points;
	return result;
}

async function streamExample(renderer: WebGLRenderer, camera: PerspectiveCamera): Promise<number> {
	const loader = new X3DLoader().setOptions({
		pointOctrees: 'stream',
		pointBudget: 2_000_000,
		pointMemoryBudget: 512 * 1024 * 1024,
		densitySize: true,
		streaming: { maxRequests: 2, minNodePixels: 100 },
	});
	const result = await loader.loadAsync('survey.x3d');
	const cloud: StreamingPointCloud | undefined = result.pointClouds[0];
	if (!cloud) return 0;
	cloud.pointBudget = 500_000;
	cloud.addEventListener('nodeload', (event) => console.log(event.node.name, event.node.count));
	cloud.addEventListener('nodeerror', (event) => console.warn(event.node.name, event.error));
	const stats: StreamingPointCloudStats = cloud.update(camera, renderer);
	const shown: number = stats.shown + stats.loaded + stats.total + stats.gpuBytes;
	loader.abort();
	cloud.dispose();
	return shown + (stats.loading ? 1 : 0);
}

const minimal = new X3DLoaderBase().register(groupingHandlers, shapeHandlers, renderingHandlers);
const document = parseX3D('<X3D><Scene/></X3D>', {
	registry: new NodeRegistry(allNodeTypes),
	url: 'a.x3d',
});
const root: X3DNode = document.scenes[0].root;
void minimal;
void streamExample;
void root;
export default loadExample;

// The colour model and X3D's LOD.
new X3DLoader().setOptions({ colorModel: 'linear' });
const lod: X3DLOD = new X3DLOD();
const level: number = lod.levelForDistance(3);
void level;

// Text: the app's fonts by family and style, and what a Text geometry tells.
import { Font } from 'three/examples/jsm/loaders/FontLoader.js';
import type { X3DTextInfo } from '@pointprops/x3d-loader';
declare const helvetiker: Font;
const withFonts = new X3DLoader().setOptions({
	fonts: {
		SANS: helvetiker,
		Roboto: {
			PLAIN: 'fonts/roboto_regular.typeface.json',
			BOLD: 'fonts/roboto_bold.typeface.json',
		},
	},
});
void withFonts;
export function textInfo(result: X3DResult): X3DTextInfo | undefined {
	let info: X3DTextInfo | undefined;
	result.scene.traverse((object) => {
		const geometry = (object as { geometry?: { userData: { text?: X3DTextInfo } } }).geometry;
		if (geometry?.userData.text) info = geometry.userData.text;
	});
	return info;
}

// The README's extension example: a material node with a material hook and animation targets.
import { Color, MeshToonMaterial, NumberKeyframeTrack, SRGBColorSpace } from 'three';
import { defineNode, type NodeHandler } from '@pointprops/x3d-loader';
const ToonMaterial = defineNode('ToonMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: { diffuseColor: ['SFColor', [0.8, 0.8, 0.8]], glow: ['SFFloat', 0] },
});
const toonHandler: NodeHandler = {
	type: ToonMaterial,
	material: (node, part, context, { appearance, texture }) =>
		part.primitive === 'triangles' && appearance && context
			? new MeshToonMaterial({
					color: new Color().setRGB(
						...(node.fields.diffuseColor as [number, number, number]),
						SRGBColorSpace,
					),
					emissiveIntensity: node.fields.glow as number,
					map: texture,
				})
			: null,
	targets: {
		diffuseColor: (node, context, animation, field) =>
			animation.materialChannels(node, context, field),
		glow: (node, context) => ({
			objects: context
				.drawnWith(node)
				.filter(([material]) => (material as MeshToonMaterial).isMeshToonMaterial)
				.map(([, object]) => object),
			property: 'material.emissiveIntensity',
			Track: NumberKeyframeTrack,
		}),
	},
};
new X3DLoader().register(toonHandler);
