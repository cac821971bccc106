// Point values and point lighting, each interpreted and decided once: the material's
// findings reach the load's warnings (positioned, strict honoured, nothing on the
// console), and how points are lit follows one rule (x3dPointLighting) whatever the
// geometry node.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { X3DLoader } from '@pointprops/x3d-loader';
import { allNodeTypes } from '@pointprops/x3d-loader/core';
import {
	PointPropertiesMaterial,
	X3D_MATERIAL,
	X3D_POINT_PROPERTIES,
	X3D_UNLIT_MATERIAL,
	x3dPointLighting,
} from '@pointprops/pointprops-material';

let consoleWarn;
beforeEach(() => {
	consoleWarn = vi.spyOn(console, 'warn').mockImplementation(() => {});
});
afterEach(() => consoleWarn.mockRestore());

const scene = (shape) => `<X3D version='4.0'><Scene>${shape}</Scene></X3D>`;
const pointsOf = (result) => {
	const found = [];
	result.scene.traverse((object) => object.isPoints && found.push(object));
	return found;
};

describe('the point material’s findings', () => {
	it('reach result.warnings with the node, field and position, not the console', async () => {
		const text = scene(`<Shape><Appearance><Material/>
<PointProperties DEF='PP' colorMode='FOO'/></Appearance><PointSet><Coordinate point='0 0 0'/></PointSet></Shape>`);
		const result = await new X3DLoader().parse(text, '', 'modes.x3d');
		const [points] = pointsOf(result);
		expect(points.material.colorMode).toBe('TEXTURE_AND_POINT_COLOR');
		expect(result.warnings.map(String)).toEqual([
			expect.stringMatching(
				/^modes\.x3d:2:\d+: PointProperties "PP" .*field colorMode: colorMode "FOO" is not one of/,
			),
		]);
		expect(consoleWarn).not.toHaveBeenCalled();
	});

	it('a value the core repairs is reported once (by the core, where it is parsed)', async () => {
		const text =
			scene(`<Shape><Appearance><Material/><PointProperties pointSizeScaleFactor='abc'/></Appearance>
<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>`);
		const result = await new X3DLoader().parse(text, '', 'once.x3d');
		expect(pointsOf(result)[0].material.pointSizeScaleFactor).toBe(1);
		expect(result.warnings).toHaveLength(1);
		expect(String(result.warnings[0])).toMatch(/PointProperties.*pointSizeScaleFactor/);
		expect(consoleWarn).not.toHaveBeenCalled();
	});

	it("the draft's pointSizeAttenuation reaches the material as attenuation, resolved by the core", async () => {
		const load = async (attributes) => {
			const text =
				scene(`<Shape><Appearance><Material/><PointProperties ${attributes}/></Appearance>
<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>`);
			const result = await new X3DLoader().parse(text, '', 'draft.x3d');
			return { attenuation: pointsOf(result)[0].material.attenuation.toArray(), result };
		};
		expect((await load(`pointSizeAttenuation='1 0.5'`)).attenuation).toEqual([1, 0.5, 0]);
		// A file that sets attenuation to its default and the draft name otherwise: attenuation wins, and says so.
		const both = await load(`attenuation='1 0 0' pointSizeAttenuation='1 0 0.5'`);
		expect(both.attenuation).toEqual([1, 0, 0]);
		expect(both.result.warnings.map(String)).toEqual([
			expect.stringMatching(
				/^draft\.x3d:1:\d+: PointProperties .*field pointSizeAttenuation: '1 0 0.5' differs from attenuation 1 0 0/,
			),
		]);
		expect(consoleWarn).not.toHaveBeenCalled();
	});

	it('are errors with strict: true', async () => {
		const text =
			scene(`<Shape><Appearance><Material/><PointProperties colorMode='FOO'/></Appearance>
<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>`);
		await expect(
			new X3DLoader().setOptions({ strict: true }).parse(text, '', 'strict.x3d'),
		).rejects.toThrow(/strict\.x3d:1:\d+: PointProperties .*colorMode "FOO"/);
	});

	it('fromX3D hands them to options.warn with the field and whose field it is', () => {
		const seen = [];
		PointPropertiesMaterial.fromX3D(
			{ colorMode: 'BOTH' },
			{ type: 'Material', shininess: 'shiny' },
			null,
			{ warn: (message, field, node) => seen.push([field, node]) },
		);
		expect(seen).toEqual([
			['shininess', 'material'],
			['colorMode', 'pointProperties'],
		]);
		expect(consoleWarn).not.toHaveBeenCalled();
	});
});

describe('point lighting, one rule', () => {
	it('x3dPointLighting: X3D 4 (lit by normals where there are some), the asked lighting, never normals without', () => {
		const rule = (facts) => x3dPointLighting({ materialType: 'Material', ...facts });
		expect(rule({ normals: true })).toEqual({ lighting: 'normals' });
		expect(rule({ normals: false })).toEqual({ lighting: 'unlit' });
		expect(rule({ normals: false, lighting: 'sphere' })).toEqual({ lighting: 'sphere' });
		expect(rule({ normals: true, lighting: 'unlit' })).toEqual({ lighting: 'unlit' });
		expect(rule({ normals: false, lighting: 'normals' })).toMatchObject({
			lighting: 'unlit',
			problem: expect.stringMatching(/needs a normal per point/),
		});
		for (const materialType of [null, 'UnlitMaterial'])
			expect(x3dPointLighting({ materialType, normals: true, lighting: 'sphere' })).toEqual({
				lighting: 'unlit',
			});
	});

	it('the loader applies it once, where the material is chosen, and warns in result.warnings', async () => {
		const text = scene(`<Shape><Appearance><Material/><PointProperties/></Appearance>
<PointSet><Coordinate point='0 0 0'/></PointSet></Shape>`);
		const result = await new X3DLoader()
			.setOptions({ pointLighting: 'normals' })
			.parse(text, '', 'lit.x3d');
		expect(pointsOf(result)[0].material.lighting).toBe('unlit');
		expect(result.warnings.map(String)).toEqual([
			expect.stringMatching(/^lit\.x3d:1:\d+: PointProperties.*needs a normal per point/),
		]);
		expect(consoleWarn).not.toHaveBeenCalled();
	});

	it('PointSet with normals is lit by them by default; lit by the option otherwise', async () => {
		const shape = (normal) => `<Shape><Appearance><Material/><PointProperties/></Appearance>
<PointSet><Coordinate point='0 0 0 1 0 0'/>${normal}</PointSet></Shape>`;
		const load = async (normal, options = {}) =>
			pointsOf(await new X3DLoader().setOptions(options).parse(scene(shape(normal))))[0].material
				.lighting;
		expect(await load(`<Normal vector='0 0 1 0 0 1'/>`)).toBe('normals');
		expect(await load('')).toBe('unlit');
		expect(await load('', { pointLighting: 'sphere' })).toBe('sphere');
	});
});

// The material stands alone (it knows no loader), so it states X3D's defaults itself;
// they must be the core's, field by field.
describe("X3D defaults: the material's and the core's agree", () => {
	const byName = new Map(allNodeTypes.map((type) => [type.name, type]));
	const cases = {
		PointProperties: X3D_POINT_PROPERTIES,
		Material: X3D_MATERIAL,
		UnlitMaterial: X3D_UNLIT_MATERIAL,
	};
	for (const [name, defaults] of Object.entries(cases)) {
		it(name, () => {
			const type = byName.get(name);
			for (const [field, value] of Object.entries(defaults)) {
				expect(type.field(field), `${name}.${field} is declared`).toBeDefined();
				const core = type.defaults[field];
				expect(
					Array.isArray(value) ? Array.from(core, (v) => Math.fround(v)) : core,
					field,
				).toEqual(Array.isArray(value) ? value.map((v) => Math.fround(v)) : value);
			}
		});
	}
});
