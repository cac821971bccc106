// X3D materials to three.js materials: colours, X3D 4 material textures, back faces.
import { describe, expect, it } from 'vitest';
import { BackSide, DoubleSide, FrontSide, NoColorSpace, SRGBColorSpace } from 'three';
import { X3DLoader, colorFromX3D } from '@pointprops/x3d-loader';

const triangle = (solid = true) =>
	`<IndexedTriangleSet solid='${solid}' index='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/><TextureCoordinate point='0 0 1 0 0 1'/></IndexedTriangleSet>`;
const pixel = (def, rgb) => `<PixelTexture DEF='${def}' image='1 1 3 ${rgb}'/>`;

async function meshesOf(appearance, geometry = triangle()) {
	const result = await new X3DLoader().parse(
		`<X3D><Scene><Shape><Appearance>${appearance}</Appearance>${geometry}</Shape></Scene></X3D>`,
		'',
		'm.x3d',
	);
	const meshes = [];
	result.scene.traverse((o) => o.isMesh && meshes.push(o));
	return { meshes, result };
}

describe('Material', () => {
	it("maps X3D's Phong fields: sRGB colours to linear, shininess × 128, 1 − transparency", async () => {
		const { meshes } = await meshesOf(
			`<Material diffuseColor='0.5 0.25 1' specularColor='0.2 0.2 0.2' emissiveColor='0.1 0 0' shininess='0.5' transparency='0.25'/>`,
		);
		const [{ material }] = meshes;
		expect(material.type).toBe('MeshPhongMaterial');
		expect(material.color.toArray()).toEqual(colorFromX3D([0.5, 0.25, 1]).toArray());
		expect(material.color.r).toBeCloseTo(Math.pow((0.5 + 0.055) / 1.055, 2.4), 9);
		expect(material.shininess).toBe(64);
		expect(material.opacity).toBe(0.75);
		expect(material.transparent).toBe(true);
		expect(material.side).toBe(FrontSide);
	});

	it("applies X3D 4's material textures as three.js maps; data maps are not sRGB", async () => {
		const { meshes, result } = await meshesOf(
			`<Material normalScale='0.5' occlusionStrength='0.7'>
${pixel('D', '0xFF0000').replace('PixelTexture', "PixelTexture containerField='diffuseTexture'")}
${pixel('E', '0x00FF00').replace('PixelTexture', "PixelTexture containerField='emissiveTexture'")}
${pixel('N', '0x8080FF').replace('PixelTexture', "PixelTexture containerField='normalTexture'")}
${pixel('O', '0xFFFFFF').replace('PixelTexture', "PixelTexture containerField='occlusionTexture'")}
${pixel('S', '0xFFFFFF').replace('PixelTexture', "PixelTexture containerField='shininessTexture'")}
</Material>`,
		);
		const [{ material }] = meshes;
		expect(Array.from(material.map.image.data.slice(0, 3))).toEqual([255, 0, 0]);
		expect(material.map.colorSpace).toBe(SRGBColorSpace);
		expect(Array.from(material.emissiveMap.image.data.slice(0, 3))).toEqual([0, 255, 0]);
		expect(material.normalMap.colorSpace).toBe(NoColorSpace);
		expect(material.normalScale.toArray()).toEqual([0.5, 0.5]);
		expect(material.aoMap.colorSpace).toBe(NoColorSpace);
		expect(material.aoMapIntensity).toBe(0.7);
		expect(result.warnings.map((w) => w.message)).toEqual(['shininessTexture is not applied']);
	});

	it('keeps Appearance.texture as the diffuse map of an X3D 3 Material', async () => {
		const { meshes } = await meshesOf(`<Material/>${pixel('T', '0x0000FF')}`);
		expect(Array.from(meshes[0].material.map.image.data.slice(0, 3))).toEqual([0, 0, 255]);
	});
});

describe('back faces', () => {
	it("draws TwoSidedMaterial's back colours on back faces, with a second mesh", async () => {
		const { meshes } = await meshesOf(
			`<TwoSidedMaterial diffuseColor='1 0 0' backDiffuseColor='0 0 1' backShininess='0.1' separateBackColor='true'/>`,
		);
		expect(meshes.map((m) => m.material.side)).toEqual([FrontSide, BackSide]);
		expect(meshes[0].geometry).toBe(meshes[1].geometry);
		expect(meshes[0].material.color.toArray()).toEqual([1, 0, 0]);
		expect(meshes[1].material.color.toArray()).toEqual([0, 0, 1]);
		expect(meshes[1].material.shininess).toBeCloseTo(12.8, 12);
	});

	it('draws a TwoSidedMaterial without separate back colours on both sides, one mesh', async () => {
		const { meshes } = await meshesOf(`<TwoSidedMaterial diffuseColor='1 0 0'/>`);
		expect(meshes.map((m) => m.material.side)).toEqual([DoubleSide]);
	});

	it("uses X3D 4's Appearance.backMaterial for the back faces of solid FALSE geometry", async () => {
		const twoSided = await meshesOf(
			`<Material diffuseColor='1 0 0'/><UnlitMaterial containerField='backMaterial' emissiveColor='0 1 0'/>`,
			triangle(false),
		);
		expect(twoSided.meshes.map((m) => [m.material.type, m.material.side])).toEqual([
			['MeshPhongMaterial', FrontSide],
			['MeshBasicMaterial', BackSide],
		]);
		expect(twoSided.result.stats.drawCalls).toBe(2);
		// Back faces of solid geometry are culled: no second draw.
		const solid = await meshesOf(
			`<Material diffuseColor='1 0 0'/><UnlitMaterial containerField='backMaterial' emissiveColor='0 1 0'/>`,
		);
		expect(solid.meshes.length).toBe(1);
	});
});
