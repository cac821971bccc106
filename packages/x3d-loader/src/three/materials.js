// Appearance + Material → a three.js material suited to the geometry part:
// MeshPhongMaterial for lit faces (X3D's diffuse/specular/emissive,
// shininess·128, 1 − transparency), MeshBasicMaterial for unlit faces,
// LineBasicMaterial for lines (X3D lines are unlit: emissiveColor), and the
// PointProperties material for points that need it (PointsMaterial otherwise).
import {
	DoubleSide,
	FrontSide,
	LineBasicMaterial,
	Matrix3,
	MeshBasicMaterial,
	MeshPhongMaterial,
	MeshStandardMaterial,
	PointsMaterial,
} from 'three';
import { colorFromX3D } from './color.js';

/** The plain field values of a node (own and defaults), for modules that know no X3DNode. */
export function fieldValues(node) {
	if (!node?.nodeType) return null;
	const values = { type: node.type };
	for (const name of node.nodeType.fields.keys())
		if (name !== 'metadata') values[name] = node.fields[name];
	if (node.has && node.has('pointSizeAttenuation') === false) delete values.pointSizeAttenuation;
	return values;
}

/**
 * The material of a Shape's geometry part; one per (appearance, kind of part), shared by USEs.
 * @param {import('../core/node.js').X3DNode | null} appearance
 * @param {import('./BuildContext.js').GeometryPart} part
 * @param {import('./BuildContext.js').BuildContext} context
 */
export function shapeMaterial(appearance, part, context) {
	const key = [
		part.primitive,
		part.vertexColors ? (part.vertexAlpha ? 'rgba' : 'rgb') : '',
		part.colorSpace ?? '',
		part.normals ? 'n' : '',
		part.solid === false ? 'double' : '',
		part.lit === false ? 'unlit' : '',
	].join('|');
	let byKey = context.shared.materialCache?.get(appearance ?? context);
	if (!context.shared.materialCache) context.shared.materialCache = new WeakMap();
	if (!byKey) {
		byKey = new Map();
		context.shared.materialCache.set(appearance ?? context, byKey);
	}
	if (!byKey.has(key)) byKey.set(key, createMaterial(appearance, part, context));
	return byKey.get(key);
}

async function createMaterial(appearance, part, context) {
	const materialNode = appearance?.fields.material ?? null;
	const textureNode = appearance?.fields.texture ?? null;
	let texture = textureNode ? await context.texture(textureNode) : null;
	if (texture && appearance.fields.textureTransform) {
		texture = transformedTexture(texture, appearance.fields.textureTransform);
	}
	let material;
	if (part.primitive === 'points')
		material = await pointsMaterial(appearance, materialNode, texture, part, context);
	else if (part.primitive === 'lines')
		material = linesMaterial(materialNode, part, appearance, context);
	else material = facesMaterial(materialNode, texture, part, appearance, context);
	if (part.vertexColors && part.colorSpace === 'srgb' && !material.isPointPropertiesMaterial)
		decodeSRGBVertexColors(material);
	if (materialNode?.def) material.name = materialNode.def;
	material.userData.x3d = { type: materialNode?.type ?? 'default' };
	return material;
}

function facesMaterial(node, texture, part, appearance, context) {
	const side = part.solid === false ? DoubleSide : FrontSide;
	const vertexColors = Boolean(part.vertexColors);
	const common = { side, vertexColors, map: texture ?? null };
	const type = node?.type;
	const lit = part.lit !== false;
	if (!node || !node.known || type === 'UnlitMaterial' || !lit) {
		if (node && !node.known) context.warn(node, `${node.type} is not supported; drawn unlit white`);
		const emissive =
			type === 'UnlitMaterial'
				? node.fields.emissiveColor
				: type === 'Material' && !lit
					? node.fields.diffuseColor
					: [1, 1, 1];
		// With vertex colours the Color node replaces the material's colour (X3D 4, 12.4.4).
		const material = new MeshBasicMaterial({
			...common,
			color: vertexColors ? 0xffffff : colorFromX3D(emissive),
		});
		return withTransparency(material, node?.fields.transparency ?? 0, part);
	}
	if (type === 'PhysicalMaterial') {
		const f = node.fields;
		// X3DOM wrote glTF's names (baseColorFactor…) before X3D 4.0 named the fields.
		const x3dom = (name, x3dName) => (node.has(name) ? f[name] : f[x3dName]);
		const base = node.has('baseColorFactor') ? f.baseColorFactor : f.baseColor;
		const material = new MeshStandardMaterial({
			...common,
			color: vertexColors ? 0xffffff : colorFromX3D(base),
			emissive: colorFromX3D(x3dom('emissiveFactor', 'emissiveColor')),
			metalness: x3dom('metallicFactor', 'metallic'),
			roughness: x3dom('roughnessFactor', 'roughness'),
		});
		if (node.has('baseColorFactor') && f.baseColorFactor[3] < 1)
			return withTransparency(material, 1 - f.baseColorFactor[3], part);
		warnUnusedTextures(node, context, [
			'baseTexture',
			'emissiveTexture',
			'metallicRoughnessTexture',
			'normalTexture',
			'occlusionTexture',
		]);
		return withTransparency(material, f.transparency, part);
	}
	const f = node.fields;
	if (type === 'TwoSidedMaterial' && f.separateBackColor) {
		context.warn(node, 'separate back colours are not drawn: both sides use the front material');
	}
	if (appearance?.fields.backMaterial)
		context.warn(appearance, 'backMaterial is not drawn: both sides use material', {
			field: 'backMaterial',
		});
	if (type === 'Material')
		warnUnusedTextures(node, context, [
			'ambientTexture',
			'diffuseTexture',
			'emissiveTexture',
			'normalTexture',
			'occlusionTexture',
			'shininessTexture',
			'specularTexture',
		]);
	const material = new MeshPhongMaterial({
		...common,
		side: type === 'TwoSidedMaterial' ? DoubleSide : side,
		color: vertexColors ? 0xffffff : colorFromX3D(f.diffuseColor),
		specular: colorFromX3D(f.specularColor),
		emissive: colorFromX3D(f.emissiveColor),
		shininess: Math.max(0, f.shininess) * 128,
	});
	return withTransparency(material, f.transparency, part);
}

function linesMaterial(node, part, appearance, context) {
	// X3D lines without normals are unlit: the Color node's colours, else emissiveColor.
	let color = [1, 1, 1];
	if (
		node?.type === 'Material' ||
		node?.type === 'UnlitMaterial' ||
		node?.type === 'TwoSidedMaterial' ||
		node?.type === 'PhysicalMaterial'
	) {
		color = node.fields.emissiveColor;
	}
	const lineProperties = appearance?.fields.lineProperties;
	if (lineProperties?.fields?.applied && lineProperties.fields.linewidthScaleFactor > 1) {
		context.warn(lineProperties, 'line widths above 1 px are not drawn by WebGL lines', {
			field: 'linewidthScaleFactor',
		});
	}
	const material = new LineBasicMaterial({
		color: part.vertexColors ? 0xffffff : colorFromX3D(color),
		vertexColors: Boolean(part.vertexColors),
	});
	return withTransparency(material, node?.fields?.transparency ?? 0, part);
}

async function pointsMaterial(appearance, materialNode, texture, part, context) {
	const pointProperties = appearance?.fields.pointProperties ?? null;
	const lighting = context.options.pointLighting;
	if (pointProperties || lighting || texture) {
		// Loaded only for scenes that need it.
		const { PointPropertiesMaterial } = await import('@pointprops/pointprops-material');
		return PointPropertiesMaterial.fromX3D(
			fieldValues(pointProperties),
			fieldValues(materialNode),
			texture,
			{
				vertexColors: Boolean(part.vertexColors),
				vertexAlpha: Boolean(part.vertexAlpha),
				vertexColorSpace: part.colorSpace ?? 'linear',
				normals: Boolean(part.normals),
				lighting: part.lit === false ? 'unlit' : lighting,
			},
		);
	}
	// X3D points without normals are unlit: emissiveColor (or the Color node), 1 px.
	const emissive = materialNode?.fields?.emissiveColor ?? [1, 1, 1];
	const material = new PointsMaterial({
		size: 1,
		sizeAttenuation: false,
		color: part.vertexColors ? 0xffffff : colorFromX3D(emissive),
		vertexColors: Boolean(part.vertexColors),
	});
	return withTransparency(material, materialNode?.fields?.transparency ?? 0, part);
}

function withTransparency(material, transparency, part) {
	const opacity = 1 - Math.min(1, Math.max(0, transparency || 0));
	material.opacity = opacity;
	material.transparent = opacity < 1 || Boolean(part.vertexAlpha);
	if (material.transparent) material.depthWrite = opacity >= 1;
	return material;
}

function warnUnusedTextures(node, context, names) {
	for (const name of names) {
		if (node.fields[name]) context.warn(node, `${name} is not applied`, { field: name });
	}
}

/** X3D TextureTransform: Tc' = −C × S × R × C × T × Tc (19775-1, 18.4.10), on a clone sharing the image. */
function transformedTexture(texture, transformNode) {
	const { center, rotation, scale, translation } = transformNode.fields;
	const result = texture.clone();
	const c = Math.cos(rotation);
	const s = Math.sin(rotation);
	// p' = S·R·(p + t + c) − c
	const tx = translation[0] + center[0];
	const ty = translation[1] + center[1];
	result.matrixAutoUpdate = false;
	result.matrix = new Matrix3().set(
		scale[0] * c,
		-scale[0] * s,
		scale[0] * (c * tx - s * ty) - center[0],
		scale[1] * s,
		scale[1] * c,
		scale[1] * (s * tx + c * ty) - center[1],
		0,
		0,
		1,
	);
	return result;
}

/** Colours stored as sRGB bytes (BinaryGeometry, uploaded as they are) are decoded in the shader. */
function decodeSRGBVertexColors(material) {
	material.onBeforeCompile = (shader) => {
		shader.vertexShader = shader.vertexShader
			.replace(
				'#include <common>',
				'#include <common>\nvec3 x3dSRGBToLinear( vec3 c ) {\n\treturn mix( c * 0.0773993808, pow( c * 0.9478672986 + 0.0521327014, vec3( 2.4 ) ), step( vec3( 0.04045 ), c ) );\n}',
			)
			.replace(
				'#include <color_vertex>',
				'#include <color_vertex>\n#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )\n\tvColor.rgb = x3dSRGBToLinear( vColor.rgb );\n#endif',
			);
	};
	material.customProgramCacheKey = () => 'x3d-srgb-vertex-colors';
}
