// Background → an entry of the result's backgrounds (document order; X3D binds
// the first): `color` (the zenith's skyColor, for scene.background or the clear
// colour) and `texture`, set when there is more than one colour: the sky and
// ground gradients as an equirectangular DataTexture (it needs no canvas), or a
// CubeTexture when all six *Url images load.
import {
	CubeTexture,
	DataTexture,
	EquirectangularReflectionMapping,
	LinearFilter,
	SRGBColorSpace,
} from 'three';
import BackgroundType from '../../../core/nodes/EnvironmentalEffects/Background.js';
import { colorFromX3D } from '../../color.js';
import { isMainScene, sortBindables } from '../../scene-graph.js';

/** Rows of the gradient texture, from nadir to zenith (0.7° each). */
const GRADIENT_ROWS = 256;
const GRADIENT_COLUMNS = 4; // every column alike: the gradient depends on the polar angle only
// X3D's images in three.js's CubeTexture slots (px nx py ny pz nz). three.js draws
// cube backgrounds with x mirrored (flipEnvMap), so the image X3D puts at +X (right)
// goes in the −X slot and shows, unmirrored, when looking along +X; front is −Z.
const CUBE_FIELDS = ['leftUrl', 'rightUrl', 'topUrl', 'bottomUrl', 'backUrl', 'frontUrl'];

async function build(node, context) {
	const f = node.fields;
	const sky = colorBands(node, 'skyColor', 'skyAngle', Math.PI, context);
	const ground = colorBands(node, 'groundColor', 'groundAngle', Math.PI / 2, context);
	const skyColor = sky.colors.length ? sky.colors : [[0, 0, 0]];
	/** @type {import('three').Texture | null} */
	let texture = await cubeTexture(node, context);
	if (!texture && (skyColor.length > 1 || ground.angles.length > 0))
		texture = gradientTexture({ colors: skyColor, angles: sky.angles }, ground);
	context.shared.backgrounds.push({
		color: colorFromX3D(skyColor[0]),
		texture,
		skyColor: Array.from(f.skyColor),
		skyAngle: Array.from(f.skyAngle),
		groundColor: Array.from(f.groundColor),
		groundAngle: Array.from(f.groundAngle),
		transparency: f.transparency,
		node,
	});
	return null;
}

/**
 * Colours and the angles where they sit: colour 0 at angle 0 (zenith for the sky,
 * nadir for the ground), colour i + 1 at angles[i]. Repairs, with a warning,
 * counts that do not match and angles that decrease or leave [0, max].
 */
function colorBands(node, colorField, angleField, max, context) {
	const values = node.fields[colorField];
	const colors = [];
	for (let i = 0; i + 2 < values.length; i += 3)
		colors.push([values[i], values[i + 1], values[i + 2]]);
	let angles = Array.from(node.fields[angleField]);
	if (colors.length === 0) angles = [];
	else if (angles.length !== colors.length - 1) {
		context.warn(
			node,
			`${angles.length} ${angleField} values need ${angles.length + 1} ${colorField} values, not ${colors.length}; the extra ones are ignored`,
			{ field: angleField },
		);
		const count = Math.min(angles.length, colors.length - 1);
		angles = angles.slice(0, count);
		colors.length = count + 1;
	}
	let previous = 0;
	let repaired = false;
	angles = angles.map((angle) => {
		const fixed = Math.min(max, Math.max(previous, Number.isFinite(angle) ? angle : previous));
		if (fixed !== angle) repaired = true;
		return (previous = fixed);
	});
	if (repaired)
		context.warn(node, `${angleField} must increase within [0, ${max.toFixed(4)}]; clamped`, {
			field: angleField,
		});
	return { colors, angles };
}

/** The sRGB colour at `angle` of a band list (the last colour beyond the last angle). */
function bandColor({ colors, angles }, angle) {
	if (angle <= 0 || angles.length === 0) return colors[0];
	for (let i = 0; i < angles.length; i++) {
		if (angle <= angles[i]) {
			const start = i === 0 ? 0 : angles[i - 1];
			const t = angles[i] > start ? (angle - start) / (angles[i] - start) : 1;
			const a = colors[i];
			const b = colors[i + 1];
			return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
		}
	}
	return colors[colors.length - 1];
}

/**
 * Sky and ground as an equirectangular texture for scene.background. Row r sits
 * at the polar angle π·(1 − (r + ½)/rows) from the zenith (three.js's equirect v
 * is 1 at the top). The ground, where it has angles, covers the sky up to its last
 * angle from the nadir. Colours are interpolated in sRGB, as the file gives them.
 */
function gradientTexture(sky, ground) {
	const data = new Uint8Array(GRADIENT_ROWS * GRADIENT_COLUMNS * 4);
	const groundEnd = ground.angles.length ? ground.angles[ground.angles.length - 1] : -1;
	for (let row = 0; row < GRADIENT_ROWS; row++) {
		const fromZenith = Math.PI * (1 - (row + 0.5) / GRADIENT_ROWS);
		const fromNadir = Math.PI - fromZenith;
		const color =
			fromNadir <= groundEnd ? bandColor(ground, fromNadir) : bandColor(sky, fromZenith);
		for (let column = 0; column < GRADIENT_COLUMNS; column++) {
			const i = (row * GRADIENT_COLUMNS + column) * 4;
			data[i] = Math.round(Math.min(1, Math.max(0, color[0])) * 255);
			data[i + 1] = Math.round(Math.min(1, Math.max(0, color[1])) * 255);
			data[i + 2] = Math.round(Math.min(1, Math.max(0, color[2])) * 255);
			data[i + 3] = 255;
		}
	}
	const texture = new DataTexture(data, GRADIENT_COLUMNS, GRADIENT_ROWS);
	texture.mapping = EquirectangularReflectionMapping;
	texture.colorSpace = SRGBColorSpace;
	texture.magFilter = LinearFilter;
	texture.minFilter = LinearFilter;
	texture.needsUpdate = true;
	texture.userData.x3d = { type: 'Background', gradient: true };
	return texture;
}

/** The six *Url images as a CubeTexture, or null (with a warning when some are given but not all load). */
async function cubeTexture(node, context) {
	const urls = CUBE_FIELDS.map((field) => Array.from(node.fields[field]));
	const given = urls.filter((list) => list.length > 0).length;
	if (given === 0) return null;
	const textures =
		given === CUBE_FIELDS.length
			? await Promise.all(urls.map((list) => context.loadTexture(list, node)))
			: [];
	if (textures.length === 0 || textures.some((texture) => !texture)) {
		const names = ['frontUrl', 'backUrl', 'leftUrl', 'rightUrl', 'topUrl', 'bottomUrl'];
		context.warn(
			node,
			`background images need all six of ${names.join(', ')} to load (${given} given); sky colours used`,
			{ field: names.find((name) => node.fields[name].length === 0) ?? 'frontUrl' },
		);
		return null;
	}
	const cube = new CubeTexture(textures.map((texture) => texture.image));
	cube.colorSpace = SRGBColorSpace;
	cube.needsUpdate = true;
	cube.userData.x3d = { type: 'Background', urls: textures.map((texture) => texture.userData.url) };
	return cube;
}

function afterBuild(context) {
	if (isMainScene(context))
		sortBindables(context, context.shared.backgrounds, (entry) => entry.node);
}

export default { type: BackgroundType, build, afterBuild };
