// Reading the survey the bench's point clouds are made from, and writing the
// files one run serves: BinaryGeometry .bin buffers, sprite PNGs, X3D scenes.
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { allNodeTypes, NodeRegistry, parseX3D } from '@pointprops/x3d-loader/core';
import { boundsOf, meanSpacing, quantize, resampleSurvey, INT16_PRECISION } from './cloud.js';
import { encodePNG, greyCircle } from './png.js';
import { benchScene } from './scene.js';

const DECODERS = {
	int16: [Int16Array, 32767],
	uint16: [Uint16Array, 65535],
	float32: [Float32Array, 1],
};

/**
 * The points of a scene's first BinaryGeometry with primType POINTS (the
 * project's fixture format; tools/ply-to-binarygeometry.js makes it from PLY),
 * read with the loader's own X3D parser and decoded to float64 as X3DOM does.
 * @returns {{ positions: Float64Array, colors: Uint8Array, count: number, title: string }}
 */
export async function readSurvey(file) {
	const document = parseX3D(await readFile(file, 'utf8'), {
		url: file,
		registry: new NodeRegistry(allNodeTypes),
	});
	const geometry = findNode(document.scenes[0].root, 'BinaryGeometry');
	const f = geometry?.fields;
	if (!f || !f.primType.some((type) => type.toUpperCase() === 'POINTS')) {
		throw new Error(`${file}: no BinaryGeometry with primType "POINTS"`);
	}
	const decoder = DECODERS[f.coordType.toLowerCase()];
	if (!decoder || /[#+]/.test(f.coord) || f.colorType.toLowerCase() !== 'uint8' || f.rgbaColors) {
		throw new Error(
			`${file}: the bench reads Int16, Uint16 or Float32 coordinates and Uint8 RGB colours, unstrided`,
		);
	}
	const [Type, precision] = decoder;
	const bytes = await readFile(join(dirname(file), f.coord));
	const codes = new Type(bytes.buffer, bytes.byteOffset, bytes.byteLength / Type.BYTES_PER_ELEMENT);
	const colorBytes = f.color ? await readFile(join(dirname(file), f.color)) : null;
	const count = codes.length / 3;
	// Unsigned types with 3 components decode around position like signed ones (docs/design.md §2).
	const center = precision === 1 ? [0, 0, 0] : f.position;
	const size = precision === 1 ? [1, 1, 1] : f.size;
	const positions = Float64Array.from(
		codes,
		(v, i) => center[i % 3] + (size[i % 3] * v) / precision,
	);
	const colors = colorBytes ? new Uint8Array(colorBytes) : new Uint8Array(count * 3).fill(255);
	if (colors.length !== count * 3) {
		throw new Error(`${file}: ${count} points but ${colors.length / 3} colours`);
	}
	return { positions, colors, count, title: document.meta.title ?? '' };
}

function findNode(node, type) {
	if (node.type === type) return node;
	for (const child of node.childNodes()) {
		const found = findNode(child, type);
		if (found) return found;
	}
	return null;
}

/** Significant digits the scene's position and size are written with (and quantised against). */
const round9 = (value) => Number(value.toPrecision(9));

/**
 * The survey in the bench's local frame, in metres: shifted so that its box's
 * lower corner is the origin (georeferenced coordinates stay out of float32),
 * scaled by `metresPerUnit`, quantised to Int16 over its box.
 */
export function prepareSurvey({ positions, colors }, { metresPerUnit = 1 } = {}) {
	const raw = boundsOf(positions);
	const local = Float64Array.from(
		positions,
		(value, i) => (value - raw.min[i % 3]) * metresPerUnit,
	);
	const exact = boundsOf(local);
	const box = { center: exact.center.map(round9), size: exact.size.map(round9) };
	return {
		box,
		count: positions.length / 3,
		codes: quantize(local, box),
		colors,
		origin: raw.min,
	};
}

/**
 * Writes the .bin buffers of every point count (the grid's, the baselines' and
 * `extraPoints`), the sprites and the scenes of every (count, texture) into `dir`,
 * and returns their names.
 */
export async function writeRunFiles(
	dir,
	survey,
	{ grid, baselinePoints, seed, path, attenuation, textureForBaselines, extraPoints = [] },
) {
	await mkdir(dir, { recursive: true });
	const spacing = meanSpacing(survey.box, survey.count);
	// Copies of the survey shift by up to half a point spacing horizontally, not at all vertically.
	const jitter = [0, 1]
		.map((k) => ((spacing / 2) * INT16_PRECISION) / survey.box.size[k])
		.concat(0);
	const clouds = new Map();
	for (const count of new Set([...grid.points, baselinePoints, ...extraPoints])) {
		const { codes, colors } = resampleSurvey(survey, count, { seed, jitter });
		const coord = `cloud-${count}-coord.bin`;
		const color = `cloud-${count}-color.bin`;
		await writeFile(join(dir, coord), codes);
		await writeFile(join(dir, color), colors);
		clouds.set(count, { coord, color });
	}
	const textures = new Map();
	for (const size of new Set([...grid.textures, textureForBaselines])) {
		if (size > 0) {
			const file = `circle-${size}.png`;
			await writeFile(join(dir, file), encodePNG(size, size, greyCircle(size)));
			textures.set(size, file);
		}
	}
	const scenes = new Map();
	for (const count of grid.points) {
		for (const texture of grid.textures) {
			const file = `scene-${count}-${texture}.x3d`;
			const text = benchScene({
				count,
				box: survey.box,
				...clouds.get(count),
				texture: textures.get(texture) ?? null,
				scale: grid.scales[0],
				attenuation,
				path,
			});
			await writeFile(join(dir, file), text);
			scenes.set(`${count}|${texture}`, file);
		}
	}
	return { clouds, textures, scenes };
}
