// ImageTexture in a real browser: a PNG written by the test, loaded through the
// LoadingManager relative to the scene, shown upright (the image's bottom row at
// t = 0, as X3D puts it), in sRGB; and a missing image is a warning, not black.
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { encodePNG } from '../support/png.js';

// Quadrants of the 2 × 2 image, as seen (top row first).
const TOP_LEFT = [255, 0, 0, 255];
const TOP_RIGHT = [0, 255, 0, 255];
const BOTTOM_LEFT = [0, 0, 255, 255];
const BOTTOM_RIGHT = [128, 128, 128, 255];

let dir;
let harness;
beforeAll(async () => {
	dir = await mkdtemp(join(tmpdir(), 'image-texture-'));
	const png = encodePNG(
		2,
		2,
		(x, y) =>
			[
				[TOP_LEFT, TOP_RIGHT],
				[BOTTOM_LEFT, BOTTOM_RIGHT],
			][y][x],
	);
	const quad = (url) => `<X3D><Scene><Viewpoint position='0 0 1' fieldOfView='1.5707963'/>
<Shape><Appearance><UnlitMaterial/><ImageTexture url='${url}'><TextureProperties magnificationFilter='NEAREST_PIXEL' minificationFilter='NEAREST_PIXEL'/></ImageTexture></Appearance>
<IndexedFaceSet coordIndex='0 1 2 3 -1'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/><TextureCoordinate point='0 0 1 0 1 1 0 1'/></IndexedFaceSet></Shape></Scene></X3D>`;
	await writeFile(join(dir, 'quadrants.png'), png);
	await writeFile(join(dir, 'quad.x3d'), quad('"images/../quadrants.png"'));
	await writeFile(join(dir, 'missing.x3d'), quad('"nowhere.png" "quadrants.png"'));
	await writeFile(join(dir, 'none.x3d'), quad('"nowhere.png"'));
	harness = await openHarness({
		entry: new URL('./pages/x3d-url.page.js', import.meta.url),
		root: dir,
	});
});
afterAll(async () => {
	await harness?.close();
	if (dir) await rm(dir, { recursive: true, force: true });
});

describe('ImageTexture', () => {
	it('shows the image upright, each texel where the texture coordinates put it', async () => {
		const { image, warnings } = await harness.call('render', harness.url + 'quad.x3d', 32);
		expect(warnings).toEqual([]);
		const pixels = new Pixels(image);
		expect(pixels.at(8, 8)).toEqual(TOP_LEFT);
		expect(pixels.at(24, 8)).toEqual(TOP_RIGHT);
		expect(pixels.at(8, 24)).toEqual(BOTTOM_LEFT);
		// sRGB 128 decoded for the texture and encoded for the canvas: 128 again.
		pixels
			.at(24, 24)
			.forEach((c, k) => expect(Math.abs(c - BOTTOM_RIGHT[k])).toBeLessThanOrEqual(1));
	});

	it('tries the next URL when one is missing, with a warning only if none loads', async () => {
		const second = await harness.call('render', harness.url + 'missing.x3d', 32);
		expect(second.warnings).toEqual([]);
		expect(new Pixels(second.image).at(8, 8)).toEqual(TOP_LEFT);
		const none = await harness.call('render', harness.url + 'none.x3d', 32);
		expect(none.warnings).toEqual([
			expect.stringMatching(
				/none\.x3d:2:\d+: ImageTexture .*texture not loaded \(nowhere\.png.*\); drawn without it/,
			),
		]);
		// Drawn without the texture: the UnlitMaterial's white, not black.
		expect(new Pixels(none.image).at(16, 16)).toEqual([255, 255, 255, 255]);
	});
});
