// GPU picking against a float64 oracle: a georeferenced survey (a Transform
// 6.26·10⁶ units from the origin around Int16-quantised BinaryGeometry, as the
// X3D loader reads it) picked point by point must come back at the input's
// coordinates to well under a millimetre, from CPU arrays (keepBinaryData) and
// from the GPU when the loader released them; a nearer mesh is what is picked;
// attributes come back as stored.
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Matrix4, Vector4 } from 'three';
import { openHarness } from '@pointprops/test/harness';
import { packBinaryGeometry } from '../support/binary-writer.js';

const SIZE = 96;
// The Transform's offset (survey units) and the quantisation box inside it: a box
// of 32.767 units quantised to Int16 has a step of exactly 0.001, so inputs given
// to the millimetre are exactly representable and the oracle is the input itself.
const OFFSET = [636590, 6260000, 400];
const BOX_CENTER = [0.5, -0.25, 63.5];
const BOX_SIZE = [32.767, 32.767, 32.767];

/** A 7 × 7 grid of survey points (float64, millimetre digits), 2.5 units apart, z varying. */
function surveyPoints() {
	const points = [];
	for (let j = 0; j < 7; j++)
		for (let i = 0; i < 7; i++)
			points.push([
				OFFSET[0] + BOX_CENTER[0] - 7.5 + 2.5 * i + 0.001 * j,
				OFFSET[1] + BOX_CENTER[1] - 7.5 + 2.5 * j + 0.007 * i,
				OFFSET[2] + BOX_CENTER[2] + 0.123 * ((i * 3 + j) % 5) - 0.25,
			]);
	return points;
}

const CAMERA = {
	type: 'perspective',
	fov: 50,
	near: 1,
	far: 500,
	position: [OFFSET[0] + BOX_CENTER[0], OFFSET[1] + BOX_CENTER[1], OFFSET[2] + BOX_CENTER[2] + 40],
	lookAt: [OFFSET[0] + BOX_CENTER[0], OFFSET[1] + BOX_CENTER[1], OFFSET[2] + BOX_CENTER[2]],
};

let harness;
let root;
beforeAll(async () => {
	root = await mkdtemp(join(tmpdir(), 'tools-picking-'));
	harness = await openHarness({ entry: new URL('./pages/tools.page.js', import.meta.url), root });
});
afterAll(async () => {
	await harness?.close();
	if (root) await rm(root, { recursive: true, force: true });
});

/** The window pixel (CSS, y down) where world point p projects, in float64. */
function pixelOf(p, { projection, view }) {
	const clip = new Vector4(p[0], p[1], p[2], 1)
		.applyMatrix4(new Matrix4().fromArray(view))
		.applyMatrix4(new Matrix4().fromArray(projection));
	return [((clip.x / clip.w + 1) / 2) * SIZE, ((1 - clip.y / clip.w) / 2) * SIZE];
}

async function writeSurvey({ mesh = false } = {}) {
	const points = surveyPoints();
	const relative = points.flatMap((p) => p.map((c, k) => c - OFFSET[k]));
	const packed = packBinaryGeometry({
		name: 'survey',
		points: relative,
		coordType: 'Int16',
		position: BOX_CENTER,
		size: BOX_SIZE,
		primType: ['POINTS'],
		vertexCount: [points.length],
	});
	for (const [name, data] of Object.entries(packed.files)) await writeFile(join(root, name), data);
	// A square over the grid's lower-left quarter, 10 units above the cloud.
	const cover = mesh
		? `<Transform translation='${BOX_CENTER[0] - 5} ${BOX_CENTER[1] - 5} ${BOX_CENTER[2] + 10}'>
			<Shape><Appearance><Material diffuseColor='1 0 0'/></Appearance><Box size='6 6 0.01'/></Shape></Transform>`
		: '';
	const x3d = `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='4.0'><Scene>
<Transform translation='${OFFSET.join(' ')}'>
	<Shape><Appearance><Material emissiveColor='1 1 1'/>
		<PointProperties pointSizeScaleFactor='5' pointSizeMinValue='5' pointSizeMaxValue='5'/></Appearance>
		${packed.element}
	</Shape>
	${cover}
</Transform></Scene></X3D>`;
	const name = mesh ? 'survey-mesh.x3d' : 'survey.x3d';
	await writeFile(join(root, name), x3d);
	return { points, url: `${harness.url}${name}` };
}

describe('picking a georeferenced BinaryGeometry survey', () => {
	for (const keepBinaryData of [true, false]) {
		it(`returns every input coordinate to < 0.05 mm (${keepBinaryData ? 'CPU arrays kept' : 'arrays released: read from the GPU'})`, async () => {
			const { points, url } = await writeSurvey();
			// The camera matrices first (a pick-less load), then the picks at the projected pixels.
			const { projection, view } = await harness.call(
				'loadAndPick',
				url,
				{ width: SIZE, height: SIZE, camera: CAMERA, keepBinaryData },
				[],
			);
			const cursors = points.map((p) => pixelOf(p, { projection, view }));
			const { hits } = await harness.call(
				'loadAndPick',
				url,
				{ width: SIZE, height: SIZE, camera: CAMERA, keepBinaryData },
				cursors,
			);
			expect(harness.errors).toEqual([]);
			let worst = 0;
			hits.forEach((hit, k) => {
				expect(hit, `point ${k}`).not.toBeNull();
				expect(hit.kind).toBe('point');
				expect(hit.index).toBe(k);
				expect(hit.source).toBe(keepBinaryData ? 'cpu' : 'gpu');
				for (let c = 0; c < 3; c++)
					worst = Math.max(worst, Math.abs(hit.position[c] - points[k][c]));
			});
			expect(worst).toBeLessThan(5e-5);
			// float32 world coordinates could not: y = 6.26·10⁶ has a spacing of 0.5.
			expect(Math.abs(Math.fround(points[3][1]) - points[3][1])).toBeGreaterThan(0.01);
		});
	}

	it('picks a nearer mesh where it covers points, and its surface point', async () => {
		const { points, url } = await writeSurvey({ mesh: true });
		const { projection, view } = await harness.call(
			'loadAndPick',
			url,
			{ width: SIZE, height: SIZE, camera: CAMERA },
			[],
		);
		// Point 0 (lower left) lies under the square; point 48 (upper right) does not.
		const cursors = [points[0], points[48]].map((p) => pixelOf(p, { projection, view }));
		const { hits } = await harness.call(
			'loadAndPick',
			url,
			{ width: SIZE, height: SIZE, camera: CAMERA },
			cursors,
		);
		expect(hits[0].kind).toBe('mesh');
		// The box's top face, 0.005 above its centre.
		expect(hits[0].position[2]).toBeCloseTo(OFFSET[2] + BOX_CENTER[2] + 10.005, 3);
		expect(hits[1]).toMatchObject({ kind: 'point', index: 48 });
	});

	it('returns nothing where nothing is drawn', async () => {
		const { url } = await writeSurvey();
		const { hits } = await harness.call(
			'loadAndPick',
			url,
			{ width: SIZE, height: SIZE, camera: CAMERA },
			[[1, 1]],
		);
		expect(hits).toEqual([null]);
	});
});

describe('picked attributes', () => {
	const description = (releaseArrays) => ({
		width: 64,
		height: 16,
		camera: { type: 'orthographic', left: 0, right: 64, top: 16, bottom: 0, near: -1, far: 1 },
		clouds: [
			{
				name: 'cloud',
				positions: [8, 8, 0, 24, 8, 0, 40, 8, 0, 56, 8, 0],
				attributes: {
					intensity: { type: 'Uint16', values: [0, 1234, 40000, 65535] },
					classification: { type: 'Uint8', values: [2, 6, 9, 255] },
					gpsTime: { type: 'Float32', values: [1.5, 2.25, 1e6, -3] },
					// Raw sRGB bytes, as BinaryGeometry uploads them.
					color: {
						type: 'Uint8',
						values: [255, 0, 0, 0, 255, 0, 0, 0, 255, 51, 102, 153],
						itemSize: 3,
						normalized: true,
					},
				},
				material: {
					pointSizeScaleFactor: 6,
					pointSizeMinValue: 6,
					pointSizeMaxValue: 6,
					vertexColors: true,
					vertexColorSpace: 'srgb',
				},
				releaseArrays,
			},
		],
	});
	for (const releaseArrays of [false, true]) {
		it(`come back as stored (${releaseArrays ? 'from the GPU' : 'from the CPU arrays'})`, async () => {
			const hits = await harness.call('pick', description(releaseArrays), [
				[8, 8],
				[24, 8],
				[40, 8],
				[56, 8],
			]);
			expect(hits.map((h) => h.index)).toEqual([0, 1, 2, 3]);
			expect(hits.map((h) => h.source)).toEqual(Array(4).fill(releaseArrays ? 'gpu' : 'cpu'));
			expect(hits.map((h) => h.attributes.intensity)).toEqual([0, 1234, 40000, 65535]);
			expect(hits.map((h) => h.attributes.classification)).toEqual([2, 6, 9, 255]);
			expect(hits.map((h) => h.attributes.gpsTime)).toEqual([1.5, 2.25, 1e6, -3]);
			// Normalized colours as getX gives them (float32 from the GPU).
			hits[3].attributes.color.forEach((c, k) => expect(c).toBeCloseTo([51, 102, 153][k] / 255, 6));
			expect(hits.map((h) => h.position)).toEqual([
				[8, 8, 0],
				[24, 8, 0],
				[40, 8, 0],
				[56, 8, 0],
			]);
		});
	}

	it('skips hidden classes (the id pass draws what the screen draws)', async () => {
		const spec = description(false);
		spec.clouds[0].hidden = [6];
		spec.pickRadius = 0;
		const hits = await harness.call('pick', spec, [
			[24, 8],
			[40, 8],
		]);
		expect(hits[0]).toBeNull();
		expect(hits[1].index).toBe(2);
	});
});
