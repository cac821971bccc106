// The control panel: what to open, how to look at it, and the per-scene
// folders (points, lights), rebuilt for every scene shown.
import GUI from 'lil-gui';
import { Color } from 'three';
import { addLightControls } from './light-controls.js';
import { addPointControls, pointMaterials } from './point-controls.js';
import { PointTools } from './tools/point-tools.js';
import { addStreamingControls } from './streaming-controls.js';

export class ViewerGUI {
	/**
	 * @param {import('./scene-view.js').SceneView} view
	 * @param {{ samples: { name: string, url: string }[], onSample: (url: string) => void, onOpen: () => void }} actions
	 */
	constructor(view, { samples, onSample, onOpen }) {
		this.view = view;
		this.gui = new GUI({ title: 'X3D viewer' });
		this.file = { open: onOpen, sample: '' };
		this.gui.add(this.file, 'open').name('Open X3D files…');
		const options = Object.fromEntries(samples.map(({ name, url }) => [name, url]));
		this.sampleMenu = this.gui.add(this.file, 'sample', options).name('sample').onChange(onSample);
		/** @type {import('lil-gui').GUI[]} */
		this.sceneFolders = [];
		/** Attribute colours, clipping, eye-dome lighting, measuring and the legend. */
		this.tools = new PointTools(view);
		view.tools = this.tools;
	}

	/** Rebuilds the folders for the scene now shown; `sampleURL` names the sample it is, if one. */
	showScene(sampleURL = '') {
		this.file.sample = sampleURL;
		this.sampleMenu.updateDisplay();
		for (const folder of this.sceneFolders) folder.destroy();
		const view = this.view;
		const materials = pointMaterials(view.scene);
		this.sceneFolders = [
			this.#addViewFolder(),
			...addStreamingControls(this.gui, view.result.pointClouds ?? []),
			...addPointControls(this.gui, materials, view.bounds.radius),
			addLightControls(this.gui, view),
			...this.tools.showScene(this.gui, [...materials.keys()]),
		];
	}

	#addViewFolder() {
		const view = this.view;
		const cameras = view.result.cameras;
		const params = {
			viewpoint: cameras.indexOf(view.viewpoint),
			back: () => view.bindViewpoint(params.viewpoint),
			playing: view.playing,
			pixelRatio: view.renderer.getPixelRatio(),
			background: view.scene.background?.isColor
				? `#${view.scene.background.getHexString()}`
				: '#000000',
		};
		const viewpoints = { 'fit all': -1 };
		cameras.forEach((camera, i) => {
			const description = camera.userData.x3d?.description || camera.name || 'Viewpoint';
			viewpoints[`${i + 1}: ${description}`] = i;
		});

		const folder = this.gui.addFolder('View');
		folder.add(params, 'viewpoint', viewpoints).onChange((index) => view.bindViewpoint(index));
		folder.add(params, 'back').name('back to viewpoint');
		const animations = view.result.animations.length;
		folder
			.add(params, 'playing')
			.name(
				animations ? `play ${animations} animation${animations > 1 ? 's' : ''}` : 'no animations',
			)
			.onChange((playing) => view.setPlaying(playing))
			.disable(animations === 0);
		folder
			.add(params, 'pixelRatio', 0.25, Math.max(2, window.devicePixelRatio * 2), 0.25)
			.name('pixel ratio')
			.onChange((ratio) => view.setPixelRatio(ratio));
		// A colour replaces a Background's sky gradient or images too.
		folder
			.addColor(params, 'background')
			.onChange((color) => (view.scene.background = new Color(color)));
		return folder;
	}
}
