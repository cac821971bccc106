// Compiled by `pnpm typecheck` (tsc): the packages' declarations must resolve and type-check.

// @pointprops/pointprops-material: the constructor, properties, fromX3D contract and the reference.
import { DataTexture, Matrix4, Points, BufferGeometry } from 'three';
import {
	PointPropertiesMaterial,
	type ClampedToDeviceRangeEvent,
	type PointLighting,
} from '@pointprops/pointprops-material';
import { fragmentColor, pointSize } from '@pointprops/pointprops-material/reference';

const pointMaterial = new PointPropertiesMaterial({
	pointSizeScaleFactor: 20,
	pointSizeMinValue: 1,
	pointSizeMaxValue: 20,
	attenuation: [1, 0, 0.01],
	colorMode: 'TEXTURE_AND_POINT_COLOR',
	map: new DataTexture(),
	color: 0xcccccc,
	emissive: 'black',
	specular: 0x222222,
	shininess: 0.2,
	ambientIntensity: 0.2,
	opacity: 1,
	vertexColors: true,
	lighting: 'sphere',
	shape: 'round',
	depth: 'sphere',
	transparent: false,
});
pointMaterial.attenuation = [0, 1, 0];
pointMaterial.color = 0xff0000;
const lighting: PointLighting = pointMaterial.lighting;
const clamped: boolean = pointMaterial.clampedToDeviceRange;
pointMaterial.addEventListener('clampedToDeviceRange', (event: ClampedToDeviceRangeEvent) => {
	const deviceMax: number = event.range[1];
	return deviceMax;
});
pointMaterial.addEventListener('dispose', () => {});
// Density-following sizes: a drawn octree of two levels, or one spacing for every point.
const dense = new PointPropertiesMaterial({ densitySize: true, densitySizeScale: 2 });
dense.setDensityTree({ spacing: 0.5, children: [{ octant: 3, spacing: 0.25 }] }, new Matrix4());
dense.setDensityTree({ spacing: 1 });
const densityOn: boolean = dense.densitySize;
void densityOn;
export const points = new Points(new BufferGeometry(), pointMaterial);
export const fromX3D = PointPropertiesMaterial.fromX3D(
	{ pointsizescalefactor: '100', pointSizeAttenuation: [1, 1] },
	{ type: 'Material', diffuseColor: [0.8, 0.8, 0.8], transparency: 0 },
	null,
	{ vertexColors: true, vertexAlpha: false, normals: false, lighting: 'sphere' },
);
export const referenceSize: number = pointSize(
	{ pointSizeScaleFactor: 1, pointSizeMinValue: 1, pointSizeMaxValue: 1, attenuation: [1, 0, 0] },
	[0, 0, -1],
	2,
	[1, 1023],
);
export const referenceColor = fragmentColor(
	{
		color: [1, 1, 1],
		emissive: [0, 0, 0],
		specular: [0, 0, 0],
		shininess: 0.2,
		ambientIntensity: 0.2,
		opacity: 1,
		lighting: 'unlit',
		shape: 'square',
	},
	[0.5, 0.5],
);
export const pointChecks = [lighting, clamped];

// Point-cloud tools.
import {
	ClassificationPalette,
	EDLPass,
	EyeDomeLighting,
	PointCloudClipping,
	PointPicker,
	type PickResult,
} from '@pointprops/pointprops-material';
import { Box3, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import {
	gradientColor,
	keptByClipping,
	scalarPosition,
} from '@pointprops/pointprops-material/reference';

const palette = new ClassificationPalette().setVisible(7, false).setColor(2, 0xaa5500);
const colored = new PointPropertiesMaterial({
	colorBy: 'elevation',
	elevationRange: [400, 500],
	elevationAxis: [0, 0, 1],
	gradient: [
		[0, 0x0000ff],
		[1, 'red'],
	],
	attributeColorWeight: 0.5,
	classificationPalette: palette,
});
colored.colorBy = 'intensity';
colored.intensityRange = [0, 4096];
colored.intensityGamma = 0.5;
colored.gradient = 'turbo';
const rangeMax: number = colored.elevationRange.y;
declare const renderer: WebGLRenderer;
const scene = new Scene();
const camera = new PerspectiveCamera();
const clipping = new PointCloudClipping({ mode: 'outside' })
	.addBox(new Box3(new Vector3(0, 0, 0), new Vector3(1, 1, 1)))
	.apply(scene, renderer);
const kept: boolean = clipping.keeps(new Vector3());
const hit: PickResult | null = new PointPicker(renderer, { radius: 3 }).pick(scene, camera, 10, 10);
const hitX: number | undefined = hit?.position.x;
const edl = new EyeDomeLighting(renderer, { strength: 1, radius: 1.4 });
edl.render(scene, camera);
export const pass = new EDLPass(scene, camera, { strength: 0.5 });
export const toolValues = [
	rangeMax,
	kept,
	hitX,
	gradientColor([[0, [0, 0, 0]]], 0.5),
	scalarPosition(1, [0, 2]),
	keptByClipping([0, 0, 0], []),
];
