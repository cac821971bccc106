// lil-gui folders for every PointPropertiesMaterial of the scene: the
// PointProperties fields, the point look (lighting mode, shape, depth) and the
// material's colours. One value goes to all the scene's point materials at once;
// the sliders start at the first material's values.
import { COLOR_MODES, LIGHTING_MODES, SHAPES } from '@pointprops/pointprops-material';

/**
 * The scene's PointPropertiesMaterials, each with whether every object drawn with it has normals.
 * @param {import('three').Object3D} scene
 * @returns {Map<import('@pointprops/pointprops-material').PointPropertiesMaterial, boolean>}
 */
export function pointMaterials(scene) {
	const materials = new Map();
	scene.traverse((object) => {
		for (const material of [object.material ?? []].flat()) {
			if (!material.isPointPropertiesMaterial) continue;
			const hasNormals = Boolean(object.geometry?.attributes.normal);
			materials.set(material, (materials.get(material) ?? true) && hasNormals);
		}
	});
	return materials;
}

/**
 * Adds the point folders to `gui`.
 * @param {import('lil-gui').GUI} gui
 * @param {Map<import('@pointprops/pointprops-material').PointPropertiesMaterial, boolean>} materials
 * @param {number} sceneRadius  sets the attenuation sliders' ranges (b·r, c·r² up to 10 across the scene)
 * @returns {import('lil-gui').GUI[]} the folders
 */
export function addPointControls(gui, materials, sceneRadius) {
	const all = [...materials.keys()];
	const first = all[0];
	const transparentAtLoad = new Map(all.map((material) => [material, material.transparent]));
	const set = (property) => (value) => {
		for (const material of all) material[property] = value;
	};
	const hex = (color) => `#${color.getHexString()}`; // sRGB, as the colour pickers show it

	const params = {
		pointSizeScaleFactor: first?.pointSizeScaleFactor ?? 1,
		pointSizeMinValue: first?.pointSizeMinValue ?? 1,
		pointSizeMaxValue: first?.pointSizeMaxValue ?? 1,
		attenuation: first?.attenuation.toArray() ?? [1, 0, 0],
		colorMode: first?.colorMode ?? 'TEXTURE_AND_POINT_COLOR',
		lighting: first?.lighting ?? 'unlit',
		shape: first?.shape ?? 'square',
		sphereDepth: first?.depth === 'sphere',
		color: first ? hex(first.color) : '#cccccc',
		emissive: first ? hex(first.emissive) : '#000000',
		specular: first ? hex(first.specular) : '#000000',
		shininess: first?.shininess ?? 0.2,
		ambientIntensity: first?.ambientIntensity ?? 0.2,
		opacity: first?.opacity ?? 1,
	};
	const upTo = (limit, value) => Math.max(limit, value * 2);

	const sizes = gui.addFolder(
		all.length
			? `PointProperties (${all.length} material${all.length > 1 ? 's' : ''})`
			: 'PointProperties (none in this scene)',
	);
	sizes
		.add(params, 'pointSizeScaleFactor', 1, upTo(64, params.pointSizeScaleFactor))
		.onChange(set('pointSizeScaleFactor'));
	sizes
		.add(params, 'pointSizeMinValue', 0, upTo(64, params.pointSizeMinValue))
		.onChange(set('pointSizeMinValue'));
	sizes
		.add(params, 'pointSizeMaxValue', 0, upTo(128, params.pointSizeMaxValue))
		.onChange(set('pointSizeMaxValue'));
	const attenuationRanges = [4, 10 / sceneRadius, 10 / sceneRadius ** 2];
	['a', 'b', 'c'].forEach((name, i) => {
		sizes
			.add(params.attenuation, String(i), 0, upTo(attenuationRanges[i], params.attenuation[i]))
			.name(`attenuation ${name}`)
			.onChange(() => set('attenuation')(params.attenuation));
	});
	const colorMode = sizes.add(params, 'colorMode', COLOR_MODES).onChange(set('colorMode'));
	// colorMode says how a sprite texture and the point colour combine: nothing to do without one.
	if (!all.some((material) => material.map)) colorMode.disable().name('colorMode (no texture)');

	const look = gui.addFolder('Point lighting');
	const withNormals = all.filter((material) => materials.get(material));
	look
		.add(
			params,
			'lighting',
			withNormals.length ? LIGHTING_MODES : LIGHTING_MODES.filter((m) => m !== 'normals'),
		)
		.onChange((mode) => {
			// X3D: points without normals are unlit; 'normals' lights only those that have them.
			for (const material of all)
				material.lighting = mode === 'normals' && !materials.get(material) ? 'unlit' : mode;
		});
	look.add(params, 'shape', SHAPES).onChange(set('shape'));
	look
		.add(params, 'sphereDepth')
		.name('sphere depth')
		.onChange((on) => set('depth')(on ? 'sphere' : 'flat'));

	const surface = gui.addFolder('Point material').close();
	surface.addColor(params, 'color').name('diffuse').onChange(set('color'));
	surface.addColor(params, 'emissive').onChange(set('emissive'));
	surface.addColor(params, 'specular').onChange(set('specular'));
	surface.add(params, 'shininess', 0, 1).onChange(set('shininess'));
	surface.add(params, 'ambientIntensity', 0, 1).onChange(set('ambientIntensity'));
	surface.add(params, 'opacity', 0, 1).onChange((opacity) => {
		for (const material of all) {
			material.opacity = opacity;
			material.transparent = transparentAtLoad.get(material) || opacity < 1;
		}
	});

	const folders = [sizes, look, surface];
	if (all.length === 0)
		for (const folder of folders) for (const controller of folder.controllers) controller.disable();
	return folders;
}
