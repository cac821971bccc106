// PixelTexture, TextureTransform and TextureProperties through the loader (Node: no images needed).
import { describe, expect, it } from 'vitest';
import { NearestFilter, RepeatWrapping, ClampToEdgeWrapping, SRGBColorSpace, Vector3 } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';

async function meshOf(appearance) {
	const text = `<X3D><Scene><Shape><Appearance>${appearance}</Appearance>
<IndexedTriangleSet index='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/><TextureCoordinate point='0 0 1 0 0 1'/></IndexedTriangleSet></Shape></Scene></X3D>`;
	const result = await new X3DLoader().parse(text, '', 'tex.x3d');
	let mesh;
	result.scene.traverse((o) => o.isMesh && (mesh = o));
	return { mesh, result };
}

describe('PixelTexture', () => {
	it('unpacks SFImage pixels of 1–4 components to RGBA, first pixel at the lower left', async () => {
		const cases = [
			['2 1 1 0x40 0xFF', [0x40, 0x40, 0x40, 255, 255, 255, 255, 255]],
			['2 1 2 0x4080 0xFF00', [0x40, 0x40, 0x40, 0x80, 255, 255, 255, 0]],
			['2 1 3 0xFF0000 0x0000FF', [255, 0, 0, 255, 0, 0, 255, 255]],
			['1 2 4 0x11223344 0xAABBCCDD', [0x11, 0x22, 0x33, 0x44, 0xaa, 0xbb, 0xcc, 0xdd]],
		];
		for (const [image, rgba] of cases) {
			const { mesh } = await meshOf(`<Material/><PixelTexture image='${image}'/>`);
			const map = mesh.material.map;
			expect(Array.from(map.image.data)).toEqual(rgba);
			expect(map.flipY).toBe(false); // row 0 of the data is t = 0, as SFImage's first row
			expect(map.colorSpace).toBe(SRGBColorSpace);
		}
	});

	it('warns about an image whose pixel count does not match, and draws without it when empty', async () => {
		const { mesh, result } = await meshOf(`<Material/><PixelTexture image='2 2 3 0xFF0000'/>`);
		expect(result.warnings.map((w) => w.message)).toContain(
			'SFImage 2×2 needs 4 pixels, found 1; the default image is used',
		);
		expect(mesh.material.map).toBe(null);
		const empty = await meshOf(`<Material/><PixelTexture/>`);
		expect(empty.mesh.material.map).toBe(null);
		expect(empty.result.warnings[0].message).toMatch(/empty or invalid image/);
	});

	it('repeats or clamps as repeatS/repeatT say, and filters as TextureProperties say', async () => {
		const { mesh } = await meshOf(`<Material/><PixelTexture image='1 1 3 0xFFFFFF' repeatS='false'>
<TextureProperties magnificationFilter='NEAREST_PIXEL' minificationFilter='NEAREST_PIXEL' boundaryModeT='CLAMP_TO_EDGE'/></PixelTexture>`);
		const map = mesh.material.map;
		expect(map.wrapS).toBe(RepeatWrapping); // TextureProperties' boundaryModeS (REPEAT) overrides repeatS
		expect(map.wrapT).toBe(ClampToEdgeWrapping);
		expect(map.magFilter).toBe(NearestFilter);
		expect(map.minFilter).toBe(NearestFilter);
		const plain = await meshOf(`<Material/><PixelTexture image='1 1 3 0xFFFFFF' repeatS='false'/>`);
		expect(plain.mesh.material.map.wrapS).toBe(ClampToEdgeWrapping);
		expect(plain.mesh.material.map.wrapT).toBe(RepeatWrapping);
	});
});

describe('TextureTransform', () => {
	// 19775-1, 18.4.10: Tc' = −C × S × R × C × T × Tc, applied to a texture coordinate Tc.
	function reference(
		[s, t],
		{ center = [0, 0], rotation = 0, scale = [1, 1], translation = [0, 0] },
	) {
		let x = s + translation[0] + center[0];
		let y = t + translation[1] + center[1];
		[x, y] = [
			Math.cos(rotation) * x - Math.sin(rotation) * y,
			Math.sin(rotation) * x + Math.cos(rotation) * y,
		];
		return [x * scale[0] - center[0], y * scale[1] - center[1]];
	}

	it('transforms texture coordinates as X3D says, on a copy of the texture', async () => {
		const transform = {
			center: [0.5, 0.25],
			rotation: 0.7,
			scale: [2, 3],
			translation: [0.1, -0.2],
		};
		const attributes = `center='${transform.center.join(' ')}' rotation='${transform.rotation}' scale='${transform.scale.join(' ')}' translation='${transform.translation.join(' ')}'`;
		const { mesh } = await meshOf(
			`<Material/><PixelTexture DEF='P' image='1 1 3 0xFFFFFF'/><TextureTransform ${attributes}/>`,
		);
		const map = mesh.material.map;
		expect(map.matrixAutoUpdate).toBe(false);
		for (const uv of [
			[0, 0],
			[1, 0],
			[0.3, 0.8],
		]) {
			const moved = new Vector3(uv[0], uv[1], 1).applyMatrix3(map.matrix);
			const expected = reference(uv, transform);
			expect(moved.x).toBeCloseTo(expected[0], 12);
			expect(moved.y).toBeCloseTo(expected[1], 12);
		}
	});
});
