// X3D Backgrounds drawn by three.js: the sky and ground gradient texture and the
// six-image cube, looked at along the axes from Viewpoints inside them.
import { crc32, deflateSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

/** An 8×8 PNG (cube faces are square), its left half one colour and its right half another, as a data: URL. */
function png([r, g, b], [r2, g2, b2] = [r, g, b]) {
	const chunk = (type, data) => {
		const body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
		const length = Buffer.alloc(4);
		length.writeUInt32BE(data.length);
		const crc = Buffer.alloc(4);
		crc.writeUInt32BE(crc32(body));
		return Buffer.concat([length, body, crc]);
	};
	const header = Buffer.alloc(13);
	header.writeUInt32BE(8, 0);
	header.writeUInt32BE(8, 4);
	header.set([8, 2, 0, 0, 0], 8); // 8-bit RGB
	const half = (rgb) => Array.from({ length: 4 }, () => rgb).flat();
	const row = [0, ...half([r, g, b]), ...half([r2, g2, b2])]; // filter byte, 8 pixels
	const png = Buffer.concat([
		Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
		chunk('IHDR', header),
		chunk('IDAT', deflateSync(Buffer.from(Array.from({ length: 8 }, () => row).flat()))),
		chunk('IEND', Buffer.alloc(0)),
	]);
	return `data:image/png;base64,${png.toString('base64')}`;
}

// Viewpoint orientations that look along each axis (the camera looks down its −Z).
const LOOK = {
	front: '0 0 1 0', // −Z
	back: '0 1 0 3.141592653589793', // +Z
	right: '0 1 0 -1.5707963267948966', // +X
	left: '0 1 0 1.5707963267948966', // −X
	top: '1 0 0 1.5707963267948966', // +Y
	bottom: '1 0 0 -1.5707963267948966', // −Y
};

/** 15×15 px: pixel 7 is on the view axis; pixels 1 and 13 are 18° to the left and right. */
async function look(background, direction) {
	const text = `<X3D version='4.0'><Scene><Viewpoint position='0 0 0' orientation='${LOOK[direction]}'/>${background}</Scene></X3D>`;
	const { image, warnings, texture } = await harness.call('renderBackground', text, { size: 15 });
	expect(warnings).toEqual([]);
	const pixels = new Pixels(image);
	const at = (x) => pixels.at(x, 7).slice(0, 3);
	return { color: at(7), left: at(1), right: at(13), texture };
}

const expectClose = (got, want) =>
	got.forEach((v, i) => expect(Math.abs(v - want[i]), `${got} vs ${want}`).toBeLessThanOrEqual(3));

describe('Background', () => {
	it('draws the sky gradient from the zenith and the ground from the nadir', async () => {
		const sky = `<Background skyColor='0 0 1 1 1 1' skyAngle='1.6' groundColor='0 1 0 1 0 0' groundAngle='1.2'/>`;
		const up = await look(sky, 'top');
		expect(up.texture).toBe('DataTexture');
		expectClose(up.color, [0, 0, 255]);
		expectClose((await look(sky, 'bottom')).color, [0, 255, 0]);
		// The horizon is π/2 from the zenith: 0.5π / 1.6 of the way from blue to white, in sRGB.
		const t = Math.PI / 2 / 1.6;
		expectClose((await look(sky, 'front')).color, [255 * t, 255 * t, 255]);
	});

	it('puts the six images on the faces X3D names', async () => {
		const colors = {
			front: [255, 0, 0],
			back: [0, 255, 0],
			right: [0, 0, 255],
			left: [255, 255, 0],
			top: [0, 255, 255],
			bottom: [255, 0, 255],
		};
		const urls = Object.entries(colors)
			.map(([face, color]) => `${face}Url='"${png(color)}"'`)
			.join(' ');
		for (const face of Object.keys(colors)) {
			const { color, texture } = await look(`<Background ${urls}/>`, face);
			expect(texture).toBe('CubeTexture');
			expect(color, face).toEqual(colors[face]);
		}
	});

	it('shows the side images unmirrored, as seen from inside the cube', async () => {
		const red = [255, 0, 0];
		const blue = [0, 0, 255];
		const images = ['front', 'back', 'right', 'left', 'top', 'bottom']
			.map((face) => `${face}Url='"${png(red, blue)}"'`)
			.join(' ');
		for (const face of ['front', 'back', 'right', 'left']) {
			const { left, right } = await look(`<Background ${images}/>`, face);
			expect(left, `${face}: left`).toEqual(red);
			expect(right, `${face}: right`).toEqual(blue);
		}
	});
});
