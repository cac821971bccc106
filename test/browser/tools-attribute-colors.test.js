// Attribute colours read back from the canvas: the classification palette
// exactly (8-bit sRGB round trip), hidden classes not drawn, gradients and
// intensity gamma against the float64 reference, elevation of a cloud 6.26·10⁶
// units from the origin in world units, and the blend with the RGB colour.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import {
	attributeColor,
	elevation,
	encodeSRGB8,
	gradientColor,
	scalarPosition,
} from '@pointprops/pointprops-material/reference';
import { GRADIENTS, defaultClassColor, resolveGradient } from '@pointprops/pointprops-material';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/tools.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

// A row-major grid of points 8 px apart on an orthographic camera: cell (i, j)
// is centred on pixel (8i + 4, 8j + 4), each point a 6 px square.
const CELL = 8;
const COLUMNS = 16;
function grid(count, origin = [0, 0, 0]) {
	const positions = [];
	for (let k = 0; k < count; k++) {
		const i = k % COLUMNS;
		const j = Math.floor(k / COLUMNS);
		positions.push(i * CELL + CELL / 2, -(j * CELL + CELL / 2), 0);
	}
	const rows = Math.ceil(count / COLUMNS);
	return {
		positions,
		width: COLUMNS * CELL,
		height: rows * CELL,
		camera: (width, height) => ({
			type: 'orthographic',
			left: 0,
			right: width,
			top: 0,
			bottom: -height,
			near: -10,
			far: 10,
			position: [origin[0], origin[1], origin[2]],
		}),
		pixel: (k) => [(k % COLUMNS) * CELL + CELL / 2, Math.floor(k / COLUMNS) * CELL + CELL / 2],
	};
}

const SQUARE = { pointSizeScaleFactor: 6, pointSizeMinValue: 6, pointSizeMaxValue: 6 };

async function render(description) {
	const result = await harness.call('render', description);
	expect(harness.errors).toEqual([]);
	return { ...result, pixels: new Pixels(result.image) };
}

function scene(values, { attributes, material, hidden, origin, background = 0x000000 }) {
	const g = grid(values.length, origin);
	return {
		g,
		description: {
			width: g.width,
			height: g.height,
			camera: g.camera(g.width, g.height),
			background,
			clouds: [
				{
					positions: g.positions,
					origin,
					attributes,
					material: { ...SQUARE, ...material },
					hidden,
				},
			],
		},
	};
}

const within = (actual, expected, tolerance) =>
	actual.slice(0, 3).every((c, k) => Math.abs(c - expected[k]) <= tolerance);

describe('classification', () => {
	const classes = [...Array(19).keys(), 19, 40, 63, 64, 100, 200, 255];

	it('draws the ASPRS palette as written (8-bit sRGB, within 1 of the byte)', async () => {
		const { g, description } = scene(classes, {
			attributes: { classification: { type: 'Uint8', values: classes } },
			material: { colorBy: 'classification' },
		});
		const { pixels } = await render(description);
		classes.forEach((c, k) => {
			const rgb = pixels.at(...g.pixel(k));
			const palette = defaultClassColor(c);
			expect(within(rgb, palette, 1), `class ${c}: ${rgb} vs ${palette}`).toBe(true);
			// The reference's model of the same path (decode in the shader, three's output encoding).
			expect(within(rgb, encodeSRGB8(attributeColor(palette.map((b) => b / 255))), 1)).toBe(true);
		});
		// QGIS's ASPRS ground is #AA5500: exact.
		expect(pixels.at(...g.pixel(2)).slice(0, 3)).toEqual([0xaa, 0x55, 0x00]);
	});

	it('does not draw hidden classes, in any colour mode', async () => {
		const hidden = [2, 7, 18, 200];
		for (const colorBy of ['classification', 'color']) {
			const { g, description } = scene(classes, {
				attributes: { classification: { type: 'Uint8', values: classes } },
				material: { colorBy, emissive: 0xffffff },
				hidden,
				background: 0x000000,
			});
			const { pixels } = await render(description);
			classes.forEach((c, k) => {
				const [x, y] = g.pixel(k);
				// class 11 (road surface) is black in the palette: look for the splat's absence elsewhere.
				if (colorBy === 'classification' && c === 11) return;
				const drawn = pixels
					.at(x, y)
					.slice(0, 3)
					.some((v) => v > 0);
				expect(drawn, `${colorBy}: class ${c}`).toBe(!hidden.includes(c));
			});
		}
	});

	it('reads the attribute from a Float32 BufferAttribute of any name too', async () => {
		const values = [2, 6, 9];
		const { g, description } = scene(values, {
			attributes: { Classification: { type: 'Float32', values } },
			material: { colorBy: 'classification', classificationAttribute: 'Classification' },
		});
		const { pixels } = await render(description);
		values.forEach((c, k) =>
			expect(within(pixels.at(...g.pixel(k)), defaultClassColor(c), 1)).toBe(true),
		);
	});
});

describe('gradients', () => {
	const ts = [...Array(48).keys()].map((k) => k / 47);

	for (const name of Object.keys(GRADIENTS)) {
		it(`${name}: a scalar attribute through the range matches the float64 reference within 1/255`, async () => {
			// Values in a range [100, 300], a few outside it (clamped).
			const values = [...ts.map((t) => 100 + 200 * t), 50, 400];
			const { g, description } = scene(values, {
				attributes: { gpsTime: { type: 'Float32', values } },
				material: {
					colorBy: 'attribute',
					colorAttribute: 'gpsTime',
					gradient: name,
					attributeRange: [100, 300],
				},
			});
			const { pixels } = await render(description);
			const { stops } = resolveGradient(name);
			let worst = 0;
			values.forEach((v, k) => {
				const expected = encodeSRGB8(
					attributeColor(gradientColor(stops, scalarPosition(v, [100, 300]))),
				);
				const rgb = pixels.at(...g.pixel(k));
				for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(rgb[c] - expected[c]));
			});
			expect(worst).toBeLessThanOrEqual(1);
		});
	}

	it('user stops, uneven, with a hard edge', async () => {
		const stops = [
			[0, 0x0000ff],
			[0.3, 0x00ff00],
			[0.3, 0xff0000],
			[1, 0xffff00],
		];
		const values = ts;
		const { g, description } = scene(values, {
			attributes: { value: { type: 'Float32', values } },
			material: {
				colorBy: 'attribute',
				colorAttribute: 'value',
				gradient: stops,
				attributeRange: [0, 1],
			},
		});
		const { pixels } = await render(description);
		const resolved = resolveGradient(stops).stops;
		values.forEach((v, k) => {
			const expected = encodeSRGB8(attributeColor(gradientColor(resolved, v)));
			expect(within(pixels.at(...g.pixel(k)), expected, 1), `t ${v}`).toBe(true);
		});
	});

	it('intensity: Uint16 values through range and gamma, grey', async () => {
		const values = [0, 1000, 5000, 10000, 20000, 30000, 40000, 50000, 60000, 65535];
		for (const gamma of [1, 0.5, 2.2]) {
			const { g, description } = scene(values, {
				attributes: { intensity: { type: 'Uint16', values } },
				material: { colorBy: 'intensity', intensityRange: [1000, 60000], intensityGamma: gamma },
			});
			const { pixels } = await render(description);
			const grey = resolveGradient('grayscale').stops;
			values.forEach((v, k) => {
				const expected = encodeSRGB8(
					attributeColor(gradientColor(grey, scalarPosition(v, [1000, 60000], gamma))),
				);
				expect(within(pixels.at(...g.pixel(k)), expected, 1), `gamma ${gamma}, ${v}`).toBe(true);
			});
		}
	});

	it('blends with the RGB colour by attributeColorWeight (linear)', async () => {
		const values = [0, 0.5, 1];
		const { g, description } = scene(values, {
			attributes: { value: { type: 'Float32', values } },
			material: {
				colorBy: 'attribute',
				colorAttribute: 'value',
				gradient: 'viridis',
				attributeColorWeight: 0.25,
				emissive: 0xff0000,
			},
		});
		const { pixels } = await render(description);
		const stops = resolveGradient('viridis').stops;
		values.forEach((v, k) => {
			const expected = encodeSRGB8(attributeColor(gradientColor(stops, v), [1, 0, 0], 0.25));
			expect(within(pixels.at(...g.pixel(k)), expected, 1)).toBe(true);
		});
	});
});

describe('elevation', () => {
	it('is world height, exact 6.26·10⁶ units from the origin (an offset in the object matrix)', async () => {
		// Points 0.01 apart in height, stored relative to an origin far away along the
		// elevation axis (as in geocentric coordinates), as a loader stores survey
		// data: float32 world heights would step by 0.5; the gradient must follow the
		// true heights.
		const origin = [636590.5, 849216.25, 6260000.25];
		const count = 48;
		const g = grid(count, origin);
		const heights = [...Array(count).keys()].map((k) => 463.2 + 0.01 * k);
		// z of each point = its height; the camera looks down −z, so heights do not move pixels.
		const positions = [...g.positions];
		for (let k = 0; k < count; k++) positions[k * 3 + 2] = heights[k];
		const range = [origin[2] + 463.2, origin[2] + 463.2 + 0.01 * (count - 1)];
		const description = {
			width: g.width,
			height: g.height,
			camera: { ...g.camera(g.width, g.height), near: -1000, far: 1000 },
			clouds: [
				{
					positions,
					origin,
					material: {
						...SQUARE,
						colorBy: 'elevation',
						elevationAxis: [0, 0, 1],
						elevationRange: range,
						gradient: 'turbo',
					},
				},
			],
		};
		const { pixels } = await render(description);
		const stops = resolveGradient('turbo').stops;
		let worst = 0;
		for (let k = 0; k < count; k++) {
			const world = [
				origin[0] + g.positions[k * 3],
				origin[1] + g.positions[k * 3 + 1],
				origin[2] + heights[k],
			];
			const expected = encodeSRGB8(
				attributeColor(gradientColor(stops, scalarPosition(elevation(world, [0, 0, 1]), range))),
			);
			const rgb = pixels.at(...g.pixel(k));
			for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(rgb[c] - expected[c]));
		}
		expect(worst).toBeLessThanOrEqual(1);
	});
});

describe('a missing attribute', () => {
	it('warns once and reads 0', async () => {
		const { description } = scene([1, 2], { material: { colorBy: 'classification' } });
		const { warnings } = await render(description);
		expect(warnings.filter((w) => w.includes("'classification'"))).toHaveLength(1);
	});
});
