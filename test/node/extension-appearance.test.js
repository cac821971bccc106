// A new appearance node is one module: its declaration (defineNode), a `material`
// hook that makes its three.js material, and `targets` that say where its animated
// fields go, registered through the public API like any of the loader's own.
import { describe, expect, it } from 'vitest';
import {
	AnimationMixer,
	LinearSRGBColorSpace,
	MeshToonMaterial,
	NumberKeyframeTrack,
	PointsMaterial,
} from 'three';
import { X3DLoader, defineNode, playX3DAnimations } from '@pointprops/x3d-loader';

const ToonMaterial = defineNode('ToonMaterial', {
	component: 'Shape',
	containerField: 'material',
	fields: { diffuseColor: ['SFColor', [0.8, 0.8, 0.8]], glow: ['SFFloat', 0] },
});

/** The module an app writes; `calls` records what the loader asked of it. */
function toonHandler(calls) {
	return {
		type: ToonMaterial,
		material(node, part, context, { appearance, texture }) {
			calls.push({ hook: 'material', primitive: part.primitive, appearance, texture });
			if (part.primitive !== 'triangles') return null; // X3D's lines and points
			const material = new MeshToonMaterial({ emissiveIntensity: node.fields.glow });
			material.color.setRGB(...node.fields.diffuseColor, LinearSRGBColorSpace);
			material.userData.colorSpace = 'srgb'; // the file's numbers, as X3D browsers mix them
			return material;
		},
		targets: {
			// The animation component's helper: diffuseColor on the property that shows it.
			diffuseColor: (node, context, animation, field) => {
				calls.push({ hook: 'targets', field });
				return animation.materialChannels(node, context, field);
			},
			// A channel of its own.
			glow: (node, context, animation, field) => {
				calls.push({ hook: 'targets', field });
				return {
					objects: context
						.drawnWith(node)
						.filter(([material]) => material.isMeshToonMaterial)
						.map(([, object]) => object),
					property: 'material.emissiveIntensity',
					Track: NumberKeyframeTrack,
				};
			},
		},
	};
}

const SCENE = `<X3D version='4.0'><Scene>
<Shape><Appearance DEF='A'><ToonMaterial DEF='T' diffuseColor='1 0 0' emissiveColor='0 0 1'/></Appearance><Box/></Shape>
<Shape><Appearance USE='A'/><PointSet><Coordinate point='0 0 0'/></PointSet></Shape>
<TimeSensor DEF='clock' cycleInterval='2' loop='true'/>
<ColorInterpolator DEF='fade' key='0 1' keyValue='1 0 0 0 0 1'/>
<ScalarInterpolator DEF='pulse' key='0 1' keyValue='0 4'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='fade' toField='set_fraction'/>
<ROUTE fromNode='fade' fromField='value_changed' toNode='T' toField='set_diffuseColor'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='pulse' toField='set_fraction'/>
<ROUTE fromNode='pulse' fromField='value_changed' toNode='T' toField='glow'/>
</Scene></X3D>`;

describe('a user-registered appearance node', () => {
	it('gets its material hook called per kind of part, and its targets for routed fields', async () => {
		const calls = [];
		const loader = new X3DLoader().register(toonHandler(calls));
		const result = await loader.parse(SCENE, '', 'toon.x3d');
		// emissiveColor is no field of ToonMaterial: the core reports it, nothing else does.
		expect(result.warnings.map((w) => w.message)).toEqual([
			'unknown field "emissiveColor" ignored',
		]);

		const materialCalls = calls.filter((call) => call.hook === 'material');
		expect(materialCalls.map((call) => call.primitive).sort()).toEqual(['points', 'triangles']);
		expect(materialCalls.every((call) => call.appearance.def === 'A')).toBe(true);
		expect(materialCalls.every((call) => call.texture === null)).toBe(true);

		const drawn = [];
		result.scene.traverse((object) => (object.isMesh || object.isPoints) && drawn.push(object));
		const mesh = drawn.find((object) => object.isMesh);
		const points = drawn.find((object) => object.isPoints);
		expect(mesh.material).toBeInstanceOf(MeshToonMaterial);
		expect(mesh.material.name).toBe('T');
		expect(mesh.material.userData.x3d).toEqual({ type: 'ToonMaterial' });
		expect(mesh.material.color.toArray()).toEqual([1, 0, 0]);
		// The hook gave null for points: X3D's unlit points (the node has no emissiveColor: white).
		expect(points.material).toBeInstanceOf(PointsMaterial);
		expect(points.material.color.toArray()).toEqual([1, 1, 1]);

		expect(calls.filter((call) => call.hook === 'targets').map((call) => call.field)).toEqual([
			'diffuseColor',
			'glow',
		]);
		const [clip] = result.animations;
		expect(clip.tracks.map((track) => track.name).sort()).toEqual(
			[`${mesh.uuid}.material.color`, `${mesh.uuid}.material.emissiveIntensity`].sort(),
		);
		const mixer = new AnimationMixer(result.scene);
		playX3DAnimations(mixer, result);
		// Half way: ColorInterpolator's HSV path from red to blue passes magenta, set as the
		// file's sRGB numbers (userData.colorSpace 'srgb').
		mixer.update(1);
		expect(mesh.material.color.toArray().map((c) => +c.toFixed(6))).toEqual([1, 0, 1]);
		expect(mesh.material.emissiveIntensity).toBeCloseTo(2, 6);
	});

	it('is, unregistered, an unknown node: left out, its faces unlit white', async () => {
		const result = await new X3DLoader().parse(SCENE, '', 'toon.x3d');
		expect(result.warnings.map((w) => w.message)).toEqual(
			expect.arrayContaining([expect.stringMatching(/^unknown node ToonMaterial/)]),
		);
		const meshes = [];
		result.scene.traverse((object) => object.isMesh && meshes.push(object));
		expect(meshes[0].material.isMeshBasicMaterial).toBe(true);
		expect(meshes[0].material.color.toArray()).toEqual([1, 1, 1]);
	});
});
