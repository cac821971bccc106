// Text in a real browser: the pixels drawn by the loader's Text geometry must
// cover the box computed here in float64 from Droid Serif's numbers (advance
// widths, kerning, ascent and descent, and the glyph's outline), seen through an
// OrthoViewpoint of 8 × 8 units at 128 × 128 pixels (16 pixels a unit), within a
// pixel; in the Appearance's colour; and solid decides whether it shows from behind.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import droidSerif from '../../packages/x3d-loader/src/three/text/fonts/serif-plain.js';

const SIZE = 128;
const PER_UNIT = SIZE / 8;

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/x3d-scene.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const scene = ({
	text,
	fontStyle = '',
	solid = false,
	behind = false,
}) => `<X3D version="4.0"><Scene>
<OrthoViewpoint fieldOfView="-4 -4 4 4" position="0 0 ${behind ? -10 : 10}" ${behind ? 'orientation="0 1 0 3.141592653589793"' : ''}/>
<Shape><Appearance><UnlitMaterial emissiveColor="1 0.5 0"/></Appearance>
  <Text string='${text}' solid="${solid}"><FontStyle ${fontStyle}/></Text>
</Shape></Scene></X3D>`;

/** The box of the pixels that are not the black clear colour, and their count and colours. */
function drawn(image) {
	const pixels = new Pixels(image);
	const box = { left: Infinity, right: -Infinity, top: Infinity, bottom: -Infinity, count: 0 };
	const colors = new Map();
	for (let y = 0; y < pixels.height; y++) {
		for (let x = 0; x < pixels.width; x++) {
			const [r, g, b] = pixels.at(x, y);
			if (r + g + b === 0) continue;
			box.left = Math.min(box.left, x);
			box.right = Math.max(box.right, x + 1);
			box.top = Math.min(box.top, y);
			box.bottom = Math.max(box.bottom, y + 1);
			box.count++;
			colors.set(`${r},${g},${b}`, (colors.get(`${r},${g},${b}`) ?? 0) + 1);
		}
	}
	return { ...box, colors };
}

// ---- float64 expectations from the font ----------------------------------

const font = droidSerif;
const H = font.glyphs.H;
/** H's top (a flat serif): the highest point of its outline. */
const capHeight = Math.max(
	...H.o
		.split(' ')
		.filter(Boolean)
		.reduce((ys, token, i, tokens) => {
			if (tokens[i - 2] === 'm' || tokens[i - 2] === 'l') ys.push(+token);
			return ys;
		}, []),
);
const kernHH = font.kerning.HH ?? 0;

/** World box (x0, x1, y0, y1) → the pixel box a renderer fills (pixel centres inside). */
function pixelBox([x0, x1, y0, y1]) {
	const px = (x) => (x + 4) * PER_UNIT;
	const py = (y) => (4 - y) * PER_UNIT;
	return {
		left: Math.round(px(x0)),
		right: Math.round(px(x1)),
		top: Math.round(py(y1)),
		bottom: Math.round(py(y0)),
	};
}

function expectBox(actual, expected) {
	for (const side of ['left', 'right', 'top', 'bottom'])
		expect(Math.abs(actual[side] - expected[side]), side).toBeLessThanOrEqual(1);
}

describe('Text drawn in the browser', () => {
	it('draws "HH" justified MIDDLE MIDDLE centred on the origin, in the material’s colour', async () => {
		const size = 2;
		const k = size / font.resolution;
		// MIDDLE MIDDLE centres the ink: H's from x_min to the second H's x_max, 0 to cap height.
		const inkWidth = (H.ha + kernHH + H.x_max - H.x_min) * k;
		const [x0, x1] = [-inkWidth / 2, inkWidth / 2];
		const baseline = (-capHeight * k) / 2;
		const { image, warnings } = await harness.call(
			'renderStill',
			scene({ text: '"HH"', fontStyle: `size="${size}" justify='"MIDDLE" "MIDDLE"'` }),
			{ size: SIZE },
		);
		expect(warnings).toEqual([]);
		const box = drawn(image);
		expectBox(box, pixelBox([x0, x1, baseline, baseline + capHeight * k]));
		// Centred: the middle of the drawn pixels is the middle of the image.
		expect(Math.abs((box.left + box.right) / 2 - SIZE / 2)).toBeLessThanOrEqual(1);
		expect(Math.abs((box.top + box.bottom) / 2 - SIZE / 2)).toBeLessThanOrEqual(1);
		// Unlit, in X3D's colour model: the file's sRGB numbers, no antialiasing.
		expect([...box.colors.keys()]).toEqual(['255,128,0']);
		expect(box.count).toBeGreaterThan(200);
	});

	it('puts the second line size·spacing below the first (BEGIN, FIRST: the first baseline at y = 0)', async () => {
		const { image } = await harness.call(
			'renderStill',
			scene({ text: '"H" "H"', fontStyle: 'size="1.5" spacing="1.25"' }),
			{ size: SIZE },
		);
		const k = 1.5 / font.resolution;
		expectBox(drawn(image), pixelBox([H.x_min * k, H.x_max * k, -1.5 * 1.25, capHeight * k]));
	});

	it('stacks vertical text down a column whose left edge is at x = 0 and top at y = 0', async () => {
		const size = 1.5;
		const k = size / font.resolution;
		const baselineInCell = (size * font.ascender) / (font.ascender - font.descender);
		const left = size / 2 - (H.ha * k) / 2; // the advance box centred on the column
		const { image } = await harness.call(
			'renderStill',
			scene({ text: '"HH"', fontStyle: `size="${size}" horizontal="false"` }),
			{ size: SIZE },
		);
		expectBox(
			drawn(image),
			pixelBox([
				left + H.x_min * k,
				left + H.x_max * k,
				-size - baselineInCell,
				-baselineInCell + capHeight * k,
			]),
		);
	});

	it('shows from behind when solid is FALSE (X3D’s default for Text), mirrored; not when TRUE', async () => {
		const front = drawn(
			(await harness.call('renderStill', scene({ text: '"HB"' }), { size: SIZE })).image,
		);
		const back = drawn(
			(await harness.call('renderStill', scene({ text: '"HB"', behind: true }), { size: SIZE }))
				.image,
		);
		expect(back.count).toBe(front.count);
		expect(back.left).toBe(SIZE - front.right);
		const culled = drawn(
			(
				await harness.call('renderStill', scene({ text: '"HB"', behind: true, solid: true }), {
					size: SIZE,
				})
			).image,
		);
		expect(culled.count).toBe(0);
	});
});
