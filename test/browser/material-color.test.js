// Fragment colours in a real browser against the float64 reference, pixel by
// pixel within 2/255: unlit and vertex colours, opacity and blending, sprites in
// every colour mode, and Blinn-Phong with sphere or per-point normals under
// directional lights (headlight, several lights, grazing and back light,
// shininess 0, a square splat's corners, zero normals).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import {
	blendOverSRGB8,
	encodeSRGB8,
	fragmentColor,
	splatPixels,
	srgbToLinear,
} from '@pointprops/pointprops-material/reference';

let harness;
beforeAll(async () => {
	harness = await openHarness({ entry: new URL('./pages/material.page.js', import.meta.url) });
});
afterAll(() => harness?.close());

const WIDTH = 160;
const HEIGHT = 48;
const TOLERANCE = 2;

// World x, y are window pixels (y up); image rows run down.
const camera = {
	type: 'orthographic',
	left: 0,
	right: WIDTH,
	top: HEIGHT,
	bottom: 0,
	near: -10,
	far: 10,
};

const linear = (hex) => [16, 8, 0].map((shift) => srgbToLinear(((hex >> shift) & 255) / 255));
const scaled = (rgb, k) => rgb.map((c) => c * k);

/** The reference's view of a material description (the constructor's documented defaults). */
function referenceParams(material) {
	const lighting = material.lighting ?? 'unlit';
	return {
		color: linear(material.color ?? 0xcccccc),
		emissive: linear(material.emissive ?? (lighting === 'unlit' ? 0xffffff : 0x000000)),
		specular: linear(material.specular ?? 0x000000),
		shininess: material.shininess ?? 0.2,
		ambientIntensity: material.ambientIntensity ?? 0.2,
		opacity: material.opacity ?? 1,
		lighting,
		shape: material.shape ?? 'square',
		colorMode: material.colorMode ?? 'TEXTURE_AND_POINT_COLOR',
		additiveColorMode: material.additiveColorMode ?? false,
		alphaTest: material.alphaTest ?? 0,
	};
}

/** Lights as the reference takes them: eye space (the camera is unrotated at the origin), colour × intensity. */
function referenceLights(scene) {
	const unit = (v) => v.map((c) => c / Math.hypot(...v));
	const lights = (scene.lights ?? []).map((light) => {
		const { type = 'directional', color, intensity, position, target = [0, 0, 0] } = light;
		const towardsLight = unit(position.map((p, i) => p - target[i]));
		const rgb = scaled(linear(color), intensity);
		if (type === 'directional') return { direction: towardsLight, color: rgb };
		const { distance = 0, decay = 2, angle = Math.PI / 3, penumbra = 0 } = light;
		const spot = { coneCos: Math.cos(angle), penumbraCos: Math.cos(angle * (1 - penumbra)) };
		return { type, position, direction: towardsLight, color: rgb, distance, decay, ...spot };
	});
	if (scene.headlight) {
		const { color = 0xffffff, intensity = 1 } = scene.headlight;
		lights.push({ direction: [0, 0, 1], color: scaled(linear(color), intensity) });
	}
	const ambientLight = scene.ambientLight
		? scaled(linear(scene.ambientLight.color), scene.ambientLight.intensity)
		: [0, 0, 0];
	return { lights, ambientLight };
}

/**
 * A splat of `size` px centred at image position `center`, drawn by its own
 * PointPropertiesMaterial; `vertex` may carry color (linear, or sRGB with
 * vertexColorSpace 'srgb') and normal.
 */
function splat(center, size, material = {}, vertex = {}) {
	return {
		center,
		size,
		material,
		vertex,
		cloud: {
			positions: [center[0], HEIGHT - center[1], 0],
			colors: vertex.color,
			colorItemSize: vertex.color?.length,
			normals: vertex.normal,
			material: {
				pointSizeScaleFactor: size,
				pointSizeMinValue: 0,
				pointSizeMaxValue: size,
				vertexColors: !!vertex.color,
				...material,
			},
		},
	};
}

/** Renders the splats and compares every pixel with the reference image. */
async function renderAndCompare(splats, scene = {}) {
	const background = scene.background ?? [0, 0, 0];
	const description = {
		width: WIDTH,
		height: HEIGHT,
		camera,
		clearColor: (background[0] << 16) | (background[1] << 8) | background[2],
		...scene,
		clouds: splats.map((s) => s.cloud),
	};
	const result = await harness.call('render', description);
	const image = new Pixels(result.image);
	const expected = expectedImage(splats, referenceLights(scene), background);
	const mismatches = [];
	let compared = 0;
	for (let y = 0; y < HEIGHT; y++) {
		for (let x = 0; x < WIDTH; x++) {
			const want = expected.get(y * WIDTH + x) ?? { rgb: background };
			if (want.ambiguous) continue;
			compared++;
			const got = image.at(x, y);
			const error = Math.max(...want.rgb.map((c, k) => Math.abs(c - got[k])));
			if (error > TOLERANCE) mismatches.push({ x, y, want: want.rgb, got: got.slice(0, 3) });
		}
	}
	expect(harness.errors).toEqual([]);
	return { mismatches: mismatches.slice(0, 5), mismatchCount: mismatches.length, compared, image };
}

function expectedImage(splats, lightContext, background) {
	const expected = new Map();
	for (const s of splats) {
		const params = referenceParams(s.material);
		const vertexColor =
			s.vertex.color &&
			(s.material.vertexColorSpace === 'srgb'
				? [...s.vertex.color.slice(0, 3).map(srgbToLinear), ...s.vertex.color.slice(3)]
				: s.vertex.color);
		const viewPosition = [s.center[0], HEIGHT - s.center[1], 0];
		const context = {
			...lightContext,
			vertexColor,
			viewPosition,
			normal: s.vertex.normal,
			texture: s.texture,
		};
		for (const { x, y, pointCoord } of splatPixels(s.center, s.size)) {
			const key = y * WIDTH + x;
			if (params.shape === 'round' && nearDiscEdge(pointCoord, s.size)) {
				expected.set(key, { ambiguous: true });
				continue;
			}
			const fragment = fragmentColor(params, pointCoord, context);
			if (fragment.discarded) continue;
			const under = expected.get(key)?.rgb ?? background;
			const rgb = s.material.transparent
				? blendOverSRGB8(fragment.rgba, under)
				: encodeSRGB8(fragment.rgba);
			expected.set(key, { rgb });
		}
	}
	return expected;
}

// Pixels whose centre lies within half a pixel of the disc's edge may go either way.
function nearDiscEdge([u, v], size) {
	const r = Math.hypot(u * 2 - 1, v * 2 - 1);
	return Math.abs(r - 1) < 1 / size;
}

function expectMatch(result) {
	expect(result.compared).toBeGreaterThan(WIDTH * HEIGHT * 0.9);
	expect(result.mismatches).toEqual([]);
}

// Five 31 px splats in a row, centred on pixel centres.
const slot = (i) => [16.5 + 32 * i, 24.5];

describe('unlit points', () => {
	it('show the emissive colour; square and round', async () => {
		const result = await renderAndCompare([
			splat(slot(0), 31, { emissive: 0xff8040 }),
			splat(slot(1), 31, { emissive: 0x2060c0, shape: 'round' }),
			splat(slot(2), 31, {}), // default: white
			splat(slot(3), 31, { emissive: 0x808080, color: 0xff0000 }), // diffuse is unused unlit
			splat(slot(4), 7, { emissive: 0x00ff00, shape: 'round' }),
		]);
		expectMatch(result);
		expect(result.image.at(16, 24).slice(0, 3)).toEqual([255, 128, 64]);
	});

	it('show vertex colours instead, linear or sRGB-encoded', async () => {
		expectMatch(
			await renderAndCompare([
				splat(slot(0), 31, { emissive: 0xff0000 }, { color: [0.2, 0.5, 0.9] }),
				splat(
					slot(1),
					31,
					{ vertexColorSpace: 'srgb', shape: 'round' },
					{ color: [0.2, 0.5, 0.9] },
				),
				splat(slot(2), 31, { vertexColorSpace: 'srgb' }, { color: [0.01, 0.03, 1] }),
			]),
		);
	});

	it('blend opacity and RGBA vertex alpha over what is behind (on the encoded values)', async () => {
		expectMatch(
			await renderAndCompare(
				[
					splat(slot(0), 31, { emissive: 0xffffff, opacity: 0.4, transparent: true }),
					splat(slot(1), 31, { transparent: true }, { color: [1, 0, 0, 0.5] }),
					splat(
						slot(2),
						31,
						{ transparent: true, opacity: 0.5, shape: 'round' },
						{ color: [0, 0, 1, 0.5] },
					),
				],
				{ background: [40, 90, 160] },
			),
		);
	});
});

describe('sprites', () => {
	// 4 × 4 RGBA8, row 0 (v = 0) first: distinct colours; alphas 255, 200, 90, 20 by row.
	const texels = [];
	for (let row = 0; row < 4; row++) {
		for (let column = 0; column < 4; column++) {
			texels.push(
				40 + 60 * column,
				230 - 50 * row,
				(column * 97 + row * 53) % 256,
				[255, 200, 90, 20][row],
			);
		}
	}
	const textureSpec = { width: 4, height: 4, data: texels, srgb: true };
	const referenceTexture = { width: 4, height: 4, data: texels, srgb: true };
	const sprite = (i, material, vertex, texture = textureSpec) => {
		const s = splat([16 + 32 * i, 24], 32, { map: texture, ...material }, vertex);
		s.texture = texture === textureSpec ? referenceTexture : texture;
		return s;
	};

	it('show the whole texture upright in each colour mode', async () => {
		expectMatch(
			await renderAndCompare([
				sprite(0, { colorMode: 'POINT_COLOR', emissive: 0x80c0ff, transparent: true }),
				sprite(1, { colorMode: 'TEXTURE_COLOR', transparent: true }),
				sprite(2, { colorMode: 'TEXTURE_AND_POINT_COLOR', emissive: 0xffa050, transparent: true }),
				sprite(3, {
					colorMode: 'TEXTURE_AND_POINT_COLOR',
					additiveColorMode: true,
					emissive: 0x304050,
					transparent: true,
				}),
				sprite(
					4,
					{ colorMode: 'TEXTURE_AND_POINT_COLOR', transparent: true },
					{ color: [0.9, 0.3, 0.1] },
				),
			]),
		);
	});

	it('alpha-test at a threshold instead of blending', async () => {
		const result = await renderAndCompare(
			[
				sprite(0, { alphaTest: 0.5 }),
				sprite(1, { alphaTest: 0.05, colorMode: 'TEXTURE_COLOR' }),
				sprite(2, { alphaTest: 0.5, shape: 'round', opacity: 0.9 }),
			],
			{ background: [0, 0, 255] },
		);
		expectMatch(result);
		// The top half of sprite 0 (rows 2 and 3, alpha 90 and 20) is discarded.
		expect(result.image.at(16, 10).slice(0, 3)).toEqual([0, 0, 255]);
		expect(result.image.at(16, 30).slice(0, 3)).not.toEqual([0, 0, 255]);
	});

	it('respect the texture’s colour space and flipY', async () => {
		const linearTexture = { ...textureSpec, srgb: false };
		const flipped = { ...textureSpec, flipY: true };
		// flipY uploads the last data row first: the reference sees the rows reversed.
		const flippedRows = [];
		for (let row = 3; row >= 0; row--) flippedRows.push(...texels.slice(row * 16, row * 16 + 16));
		const a = sprite(0, { colorMode: 'TEXTURE_COLOR', alphaTest: 0.05 }, undefined, linearTexture);
		a.texture = { ...linearTexture };
		const b = sprite(1, { colorMode: 'TEXTURE_COLOR', alphaTest: 0.05 }, undefined, flipped);
		b.texture = { width: 4, height: 4, data: flippedRows, srgb: true };
		expectMatch(await renderAndCompare([a, b]));
	});
});

describe('sphere lighting', () => {
	const material = {
		lighting: 'sphere',
		shape: 'round',
		color: 0xc08040,
		specular: 0x808080,
		shininess: 0.3,
	};

	it('under the headlight and an ambient light', async () => {
		expectMatch(
			await renderAndCompare(
				[
					splat(slot(0), 31, material),
					splat(slot(1), 31, { ...material, emissive: 0x202020, ambientIntensity: 1 }),
					splat(slot(2), 31, { ...material, shape: 'square' }), // corners: N in the screen plane
					splat(slot(3), 31, { ...material, shininess: 0 }), // pow(0, 0)
					splat(slot(4), 31, { ...material, shininess: 1, specular: 0xffffff }),
				],
				{ headlight: { intensity: 0.9 }, ambientLight: { color: 0x406080, intensity: 0.5 } },
			),
		);
	});

	it('under several coloured directional lights', async () => {
		expectMatch(
			await renderAndCompare(
				[
					splat(slot(0), 31, material),
					splat(slot(1), 31, { ...material, shape: 'square' }),
					splat(slot(2), 31, { ...material, color: 0xffffff, specular: 0x000000 }, {}),
					splat(slot(3), 31, material, { color: [0.1, 0.6, 0.2] }), // vertex colour as diffuse
				],
				{
					lights: [
						{ color: 0xffcc88, intensity: 0.8, position: [1, 1, 1] },
						{ color: 0x4488ff, intensity: 1.5, position: [-1, -0.2, 0.5] },
						{ color: 0xffffff, intensity: 0.3, position: [0, 0, 1] },
					],
				},
			),
		);
	});

	it('with grazing light (N·L → 0) and light from straight behind (L = −V)', async () => {
		const result = await renderAndCompare(
			[
				splat(slot(0), 31, { ...material, shape: 'square' }),
				splat(slot(1), 31, { ...material, shininess: 0 }),
				splat(slot(2), 31, { ...material, emissive: 0x101010 }),
			],
			{
				lights: [
					{ color: 0xffffff, intensity: 1, position: [1, 0, 0] }, // grazing at the centre
					{ color: 0xffffff, intensity: 1, position: [0, 0, -1] }, // from behind
				],
			},
		);
		expectMatch(result);
		// The left half of each splat faces away from both lights: black, not NaN noise.
		expect(result.image.at(6, 24).slice(0, 3)).toEqual([0, 0, 0]);
	});
});

describe('point and spot lights (three.js falloff)', () => {
	const material = {
		lighting: 'sphere',
		shape: 'round',
		color: 0xd0d0d0,
		specular: 0x606060,
		shininess: 0.4,
	};
	const lights = [
		{ type: 'point', color: 0xffddaa, intensity: 600, position: [40, 40, 20], decay: 2 },
		{
			type: 'point',
			color: 0x88aaff,
			intensity: 3,
			position: [140, 10, 10],
			distance: 60,
			decay: 1,
		},
		{
			type: 'spot',
			color: 0xffffff,
			intensity: 2,
			position: [80, 24, 40],
			target: [80, 24, 0],
			angle: 0.7,
			penumbra: 0.4,
			decay: 0,
		},
		{
			type: 'spot',
			color: 0xff0000,
			intensity: 1,
			position: [16, 24, 30],
			target: [16, 24, 0],
			angle: 0.3,
			decay: 0,
		}, // penumbra 0
	];

	it('light sphere-lit splats, inside and outside the cones and cut-off distances', async () => {
		expectMatch(
			await renderAndCompare(
				[0, 1, 2, 3, 4].map((i) => splat(slot(i), 31, material)),
				{ lights },
			),
		);
	});

	it('light normal-lit points', async () => {
		expectMatch(
			await renderAndCompare(
				[0, 1, 2, 3, 4].map((i) =>
					splat(
						slot(i),
						31,
						{ ...material, lighting: 'normals', shape: 'square' },
						{ normal: [0.2 * (i - 2), 0.3, 1] },
					),
				),
				{ lights },
			),
		);
	});
});

describe('normal lighting', () => {
	const material = {
		lighting: 'normals',
		color: 0x60a0e0,
		specular: 0xffffff,
		shininess: 0.1,
		emissive: 0x080808,
	};

	it('lights each point by its normal, uniformly across the splat; a zero normal faces the viewer', async () => {
		const result = await renderAndCompare(
			[
				splat(slot(0), 31, material, { normal: [0, 0, 1] }),
				splat(slot(1), 31, material, { normal: [0, 3, 1] }), // not unit length
				splat(slot(2), 31, material, { normal: [-1, 0, 0] }), // faces away from the light
				splat(slot(3), 31, material, { normal: [0, 0, 0] }),
				splat(
					slot(4),
					31,
					{ ...material, shape: 'round', shininess: 0 },
					{ normal: [0.3, -0.4, 0.8], color: [1, 0.2, 0.2] },
				),
			],
			{
				lights: [{ color: 0xffffff, intensity: 1, position: [0.5, 1, 1] }],
				ambientLight: { color: 0xffffff, intensity: 0.3 },
			},
		);
		expectMatch(result);
		expect(result.image.at(16, 10)).toEqual(result.image.at(20, 36));
	});
});

describe('three.js scene features', () => {
	it("fog: a fogged splat matches three's PointsMaterial under the same fog", async () => {
		const at = (x, z) => [x, HEIGHT / 2, z];
		const clouds = (material) => [
			{
				positions: [...at(20.5, -1), ...at(60.5, -3), ...at(100.5, -5), ...at(140.5, -8)],
				...material,
			},
		];
		const scene = (material) => ({
			width: WIDTH,
			height: HEIGHT,
			camera,
			fog: { color: 0x336699, near: 2, far: 7 },
			clouds: clouds(material),
		});
		const ours = await harness.call(
			'render',
			scene({ material: { emissive: 0xffcc00, pointSizeScaleFactor: 9, pointSizeMaxValue: 9 } }),
		);
		const three = await harness.call(
			'render',
			scene({ pointsMaterial: { color: 0xffcc00, size: 9, sizeAttenuation: false } }),
		);
		const [a, b] = [new Pixels(ours.image), new Pixels(three.image)];
		for (const x of [20, 60, 100, 140]) expect(a.at(x, HEIGHT / 2)).toEqual(b.at(x, HEIGHT / 2));
		expect(a.at(20, HEIGHT / 2)).not.toEqual(a.at(100, HEIGHT / 2)); // the fog does something
	});

	it('clipping planes: points on the clipped side are not drawn', async () => {
		const keepRightOf80 = { clippingPlanes: [[1, 0, 0, -80]] };
		const result = await harness.call('render', {
			width: WIDTH,
			height: HEIGHT,
			camera,
			clouds: [
				splat(slot(1), 15, { emissive: 0xff0000, ...keepRightOf80 }).cloud,
				splat(slot(3), 15, { emissive: 0x00ff00, ...keepRightOf80 }).cloud,
			],
		});
		const image = new Pixels(result.image);
		expect(image.at(48, 24).slice(0, 3)).toEqual([0, 0, 0]);
		expect(image.at(112, 24).slice(0, 3)).toEqual([0, 255, 0]);
	});
});
