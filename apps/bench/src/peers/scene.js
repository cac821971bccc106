// The peers' X3D scenes: one cloud (the bench's BinaryGeometry data of the peers'
// point count) written twice, as X3DOM BinaryGeometry and as a text PointSet of the
// same decoded positions and colours, each with the Viewpoint in Listing 3.3's
// Transform and one PointProperties. There is no TimeSensor: every engine's page
// sets the Transform's translation for each frame time (scene.js, translationAt),
// so that a browser's own clock cannot move the camera between frames.
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { dequantize } from '../cloud.js';

const numbers = (values) => values.map((value) => Number(value.toPrecision(9))).join(' ');

/**
 * Positions as the text of a Coordinate's point field: the float64 decode of the
 * Int16 codes with 8 significant digits, more than float32 keeps.
 */
export function pointText(codes, box) {
	const positions = dequantize(codes, box);
	const parts = new Array(positions.length);
	for (let i = 0; i < positions.length; i++) parts[i] = Number(positions[i].toPrecision(8));
	return parts.join(' ');
}

/** Uint8 colours as a Color's color field: c / 255 with 4 decimals, which round back to c. */
export function colorText(colors) {
	const parts = new Array(colors.length);
	for (let i = 0; i < colors.length; i++) parts[i] = Number((colors[i] / 255).toFixed(4));
	return parts.join(' ');
}

/**
 * @param {object} options
 * @param {string} options.title
 * @param {string} options.geometry  the geometry node's XML
 * @param {{ scale: number, attenuation: number[] }} options.pointProperties  min 1, max = scale
 * @param {{ position: number[], orientation: number[] }} options.path  scene.js cameraPath
 */
export function peerScene({ title, geometry, pointProperties, path }) {
	const { scale, attenuation } = pointProperties;
	return `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Immersive" version="4.0">
	<head>
		<meta name="title" content="${title}"/>
		<meta name="description" content="pointprops bench, peers block: Listing 3.3's Viewpoint and Transform, moved by the page"/>
	</head>
	<Scene>
		<NavigationInfo headlight="false" type='"NONE"'/>
		<Background skyColor="0 0 0"/>
		<Transform DEF="vp0Trans">
			<Viewpoint DEF="vp0" description="perspective" position="${numbers(path.position)}" orientation="${numbers(path.orientation)}"/>
		</Transform>
		<Shape>
			<Appearance>
				<PointProperties pointSizeScaleFactor="${scale}" pointSizeMinValue="1" pointSizeMaxValue="${scale}" attenuation="${numbers(attenuation)}"/>
			</Appearance>
			${geometry}
		</Shape>
	</Scene>
</X3D>
`;
}

/**
 * Writes the two scenes of one cloud into `dir` from its .bin files (written by
 * survey.js writeRunFiles): `peers-binary.x3d` and `peers-text.x3d`.
 * @returns {Promise<{ binary: string, text: string, count: number }>} file names
 */
export async function writePeerScenes(dir, { coord, color }, { box, path, pointProperties }) {
	const codeBytes = await readFile(join(dir, coord));
	const codes = new Int16Array(codeBytes.buffer, codeBytes.byteOffset, codeBytes.byteLength / 2);
	const colors = new Uint8Array(await readFile(join(dir, color)));
	const count = codes.length / 3;
	const binary = `<BinaryGeometry DEF="cloud" vertexCount="${count}" primType='"POINTS"' position="${numbers(box.center)}" size="${numbers(box.size)}" coord="${coord}" color="${color}" coordType="Int16" colorType="Uint8"/>`;
	const text = `<PointSet DEF="cloud">
				<Coordinate point="${pointText(codes, box)}"/>
				<Color color="${colorText(colors)}"/>
			</PointSet>`;
	const files = { binary: 'peers-binary.x3d', text: 'peers-text.x3d', count };
	for (const [kind, geometry] of [
		['binary', binary],
		['text', text],
	]) {
		const title = `pointprops bench peers: ${count} points, ${kind === 'binary' ? 'BinaryGeometry' : 'PointSet'}`;
		await writeFile(join(dir, files[kind]), peerScene({ title, geometry, pointProperties, path }));
	}
	return files;
}
