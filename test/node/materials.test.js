// X3D materials to three.js materials: colours, X3D 4 material textures, back faces.
import { describe, expect, it } from 'vitest';
import { BackSide, DoubleSide, FrontSide, NoColorSpace, SRGBColorSpace } from 'three';
import { X3DLoader, colorFromX3D } from '@pointprops/x3d-loader';

const triangle = (solid = true) =>
	`<IndexedTriangleSet solid='${solid}' index='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/><TextureCoordinate point='0 0 1 0 0 1'/></IndexedTriangleSet>`;
const pixel = (def, rgb) => `<PixelTexture DEF='${def}' image='1 1 3 ${rgb}'/>`;

async function meshesOf(appearance, geometry = triangle(), options = {}) {
	const result = await new X3DLoader()
		.setOptions(options)
		.parse(
			`<X3D><Scene><Shape><Appearance>${appearance}</Appearance>${geometry}</Shape></Scene></X3D>`,
			'',
			'm.x3d',
		);
	const meshes = [];
	result.scene.traverse((o) => o.isMesh && meshes.push(o));
	return { meshes, result };
}

describe('Material', () => {
	it("maps X3D's Phong fields: sRGB colours as they are (default), shininess × 128, 1 − transparency", async () => {
		const material = `<Material diffuseColor='0.5 0.25 1' specularColor='0.2 0.2 0.2' emissiveColor='0.1 0 0' shininess='0.5' transparency='0.25' ambientIntensity='0.3'/>`;
		const [{ material: x3d }] = (await meshesOf(material)).meshes;
		expect(x3d.type).toBe('MeshPhongMaterial');
		expect(x3d.color.toArray()).toEqual([0.5, 0.25, 1]);
		expect(x3d.specular.toArray()).toEqual([0.2, 0.2, 0.2]);
		expect(x3d.userData.x3dShading).toEqual({ space: 'srgb', lit: true });
		expect(x3d.userData.ambientIntensity).toBe(0.3);
		expect(x3d.shininess).toBe(64);
		expect(x3d.opacity).toBe(0.75);
		expect(x3d.transparent).toBe(true);
		expect(x3d.side).toBe(FrontSide);
		// three.js's linear workflow: linear colours, still X3D's lighting equation.
		const [{ material: linear }] = (await meshesOf(material, triangle(), { colorModel: 'linear' }))
			.meshes;
		expect(linear.color.toArray()).toEqual(colorFromX3D([0.5, 0.25, 1]).toArray());
		expect(linear.color.r).toBeCloseTo(Math.pow((0.5 + 0.055) / 1.055, 2.4), 9);
		expect(linear.userData.x3dShading).toEqual({ space: 'linear', lit: true });
	});

	it('replaces three.js’s Blinn-Phong accumulation with X3D’s equation', async () => {
		const [{ material }] = (await meshesOf('<Material/>')).meshes;
		const { ShaderLib } = await import('three');
		const shader = {
			vertexShader: ShaderLib.phong.vertexShader,
			fragmentShader: ShaderLib.phong.fragmentShader,
			outputColorSpace: SRGBColorSpace,
			uniforms: {},
		};
		material.onBeforeCompile(shader);
		expect(shader.fragmentShader).not.toMatch(/lights_fragment_begin|lights_phong_fragment/);
		expect(shader.fragmentShader).toMatch(/reflectedLight\.indirectDiffuse = x3dLighting\(/);
		expect(Object.keys(shader.uniforms).sort()).toEqual(
			['x3dAmbientIntensity', 'x3dLightCount', 'x3dLights'].sort(),
		);
	});

	it('keeps PhysicalMaterial in linear RGB under the default colour model', async () => {
		const [{ material }] = (await meshesOf(`<PhysicalMaterial baseColor='0.5 0.5 0.5'/>`)).meshes;
		expect(material.type).toBe('MeshStandardMaterial');
		expect(material.color.r).toBeCloseTo(Math.pow((0.5 + 0.055) / 1.055, 2.4), 9);
		expect(material.userData.x3dShading).toBeUndefined(); // three's own shading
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
