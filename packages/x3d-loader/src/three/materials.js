// Appearance + Material → a three.js material suited to the geometry part:
// MeshPhongMaterial for lit faces (X3D's diffuse/specular/emissive,
// shininess·128, 1 − transparency), MeshBasicMaterial for unlit faces,
// LineBasicMaterial for lines (X3D lines are unlit: emissiveColor), and the
// PointProperties material for points that need it (PointsMaterial otherwise).
import {
	BackSide,
	DoubleSide,
	FrontSide,
	LineBasicMaterial,
	Matrix3,
	MeshBasicMaterial,
	MeshPhongMaterial,
	MeshStandardMaterial,
	NoColorSpace,
	PointsMaterial,
} from 'three';
import { colorIn, materialSpace } from './shading/color-model.js';
import { shadeAsX3D } from './shading/patch.js';

/** The plain field values of a node (own and defaults), for modules that know no X3DNode. */
export function fieldValues(node) {
	if (!node?.nodeType) return null;
	const values = { type: node.type };
	for (const name of node.nodeType.fields.keys())
		if (name !== 'metadata') values[name] = node.fields[name];
	return values;
}

/**
 * The material of a Shape's geometry part; one per (appearance, kind of part), shared by USEs.
 * @param {import('../core/node.js').X3DNode | null} appearance
 * @param {Omit<import('./BuildContext.js').GeometryPart, 'geometry'>} part  its flags (the geometry is not read)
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
		part.densitySize ? 'density' : '',
	].join('|');
	// Shared with the Inlines' contexts; a Shape without Appearance gets its context's defaults.
	const cache = (context.shared.materialCache ??= new WeakMap());
	const owner = appearance ?? context;
	let byKey = cache.get(owner);
	if (!byKey) cache.set(owner, (byKey = new Map()));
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
	else material = await facesMaterial(materialNode, texture, part, appearance, context);
	// The colour model's working space, vertex colours and X3D's lighting (./shading/).
	for (const shaded of [material, material.userData.backMaterial]) {
		if (!shaded || shaded.isPointPropertiesMaterial) continue;
		shadeAsX3D(shaded, {
			space: shaded.userData.colorSpace,
			vertexColorSpace: part.colorSpace ?? 'linear',
			lit: shaded.isMeshPhongMaterial,
			ambientIntensity: shaded.userData.ambientIntensity,
		});
	}
	if (materialNode?.def) material.name = materialNode.def;
	material.userData.x3d = { type: materialNode?.type ?? 'default' };
	return material;
}

async function facesMaterial(node, texture, part, appearance, context) {
	const type = node?.known ? node.type : null;
	const lit = part.lit !== false;
	const material = await faceMaterialOf(node, type, texture, part, context, lit);
	// Back faces: TwoSidedMaterial's back colours, or X3D 4's Appearance.backMaterial.
	let back = null;
	if (type === 'TwoSidedMaterial') {
		if (node.fields.separateBackColor)
			back = phongMaterial(backFieldsOf(node.fields), texture, part, spaceOf(type, context));
		else material.side = DoubleSide;
	} else if (appearance?.fields.backMaterial && part.solid === false && lit) {
		const backNode = appearance.fields.backMaterial;
		back = await faceMaterialOf(
			backNode,
			backNode.known ? backNode.type : null,
			texture,
			part,
			context,
			lit,
		);
	}
	if (back) {
		// The Shape draws the geometry twice: front faces with this material, back faces with that.
		material.side = FrontSide;
		back.side = BackSide;
		back.userData.x3d = {
			type: node?.type === 'TwoSidedMaterial' ? 'TwoSidedMaterial (back)' : 'backMaterial',
		};
		material.userData.backMaterial = back;
	}
	return material;
}

async function faceMaterialOf(node, type, texture, part, context, lit) {
	if (node && !node.known) context.warn(node, `${node.type} is not supported; drawn unlit white`);
	const maps = type ? await materialMaps(node, context) : {};
	const space = spaceOf(type, context);
	if (!type || type === 'UnlitMaterial' || !lit) {
		const emissive =
			type === 'UnlitMaterial'
				? node.fields.emissiveColor
				: type && !lit
					? diffuseOf(node)
					: [1, 1, 1];
		// With vertex colours the Color node replaces the material's colour (X3D 4, 12.4.4).
		const material = new MeshBasicMaterial({
			...sideAndColors(part),
			map: maps.map ?? texture ?? null,
			color: part.vertexColors ? 0xffffff : colorIn(space, emissive),
		});
		return withTransparency(material, node?.fields.transparency ?? 0, part, space);
	}
	if (type === 'PhysicalMaterial') {
		const f = node.fields;
		// X3DOM wrote glTF's names (baseColorFactor…) before X3D 4.0 named the fields.
		const x3dom = (name, x3dName) => (node.has(name) ? f[name] : f[x3dName]);
		const material = new MeshStandardMaterial({
			...sideAndColors(part),
			...maps,
			map: maps.map ?? texture ?? null,
			color: part.vertexColors ? 0xffffff : colorIn(space, diffuseOf(node)),
			emissive: colorIn(space, x3dom('emissiveFactor', 'emissiveColor')),
			metalness: x3dom('metallicFactor', 'metallic'),
			roughness: x3dom('roughnessFactor', 'roughness'),
		});
		applyMapStrengths(material, f);
		const transparency = node.has('baseColorFactor') ? 1 - f.baseColorFactor[3] : f.transparency;
		return withTransparency(material, transparency, part, space);
	}
	const material = phongMaterial(node.fields, maps.map ?? texture, part, space);
	Object.assign(material, maps, { map: maps.map ?? texture ?? null });
	applyMapStrengths(material, node.fields);
	return material;
}

/** X3D's Phong material (Material, or the front or back of a TwoSidedMaterial) as MeshPhongMaterial, lit by X3D's equation. */
function phongMaterial(f, map, part, space) {
	const material = new MeshPhongMaterial({
		...sideAndColors(part),
		map: map ?? null,
		color: part.vertexColors ? 0xffffff : colorIn(space, f.diffuseColor),
		specular: colorIn(space, f.specularColor),
		emissive: colorIn(space, f.emissiveColor),
		shininess: Math.max(0, f.shininess) * 128,
	});
	material.userData.ambientIntensity = f.ambientIntensity ?? 0.2;
	return withTransparency(material, f.transparency, part, space);
}

/** TwoSidedMaterial's back* fields under the names of the front ones. */
function backFieldsOf(f) {
	return {
		diffuseColor: f.backDiffuseColor,
		specularColor: f.backSpecularColor,
		emissiveColor: f.backEmissiveColor,
		shininess: f.backShininess,
		transparency: f.backTransparency,
		ambientIntensity: f.backAmbientIntensity,
	};
}

const diffuseOf = (node) =>
	node.type === 'PhysicalMaterial'
		? node.has('baseColorFactor')
			? node.fields.baseColorFactor
			: node.fields.baseColor
		: (node.fields.diffuseColor ?? [1, 1, 1]);

const sideAndColors = (part) => ({
	side: part.solid === false ? DoubleSide : FrontSide,
	vertexColors: Boolean(part.vertexColors),
});

/** X3D 4 material textures → three.js maps. Colour maps are sRGB; the others hold data. */
const MAPS = {
	Material: {
		diffuseTexture: 'map',
		emissiveTexture: 'emissiveMap',
		normalTexture: 'normalMap',
		occlusionTexture: 'aoMap',
		specularTexture: 'specularMap',
	},
	PhysicalMaterial: {
		baseTexture: 'map',
		emissiveTexture: 'emissiveMap',
		normalTexture: 'normalMap',
		occlusionTexture: 'aoMap',
		metallicRoughnessTexture: ['metalnessMap', 'roughnessMap'], // glTF's channels, as three.js reads them
	},
	UnlitMaterial: { emissiveTexture: 'map' },
	TwoSidedMaterial: {},
};
const UNAPPLIED = {
	Material: ['ambientTexture', 'shininessTexture'],
	UnlitMaterial: ['normalTexture'],
};
const DATA_MAPS = new Set(['normalMap', 'aoMap', 'specularMap', 'metalnessMap', 'roughnessMap']);

async function materialMaps(node, context) {
	const maps = {};
	for (const [field, targets] of Object.entries(MAPS[node.type] ?? {})) {
		const textureNode = node.fields[field];
		if (!textureNode) continue;
		const texture = await context.texture(textureNode);
		if (!texture) continue;
		for (const target of [targets].flat())
			maps[target] = DATA_MAPS.has(target) ? asData(texture) : texture;
	}
	for (const field of UNAPPLIED[node.type] ?? []) {
		if (node.fields[field]) context.warn(node, `${field} is not applied`, { field });
	}
	return maps;
}

/** A copy of a texture (sharing its image) read as data, not as an sRGB colour. */
function asData(texture) {
	const data = texture.clone();
	data.colorSpace = NoColorSpace;
	return data;
}

function applyMapStrengths(material, f) {
	if (material.normalMap) material.normalScale.set(f.normalScale, f.normalScale);
	if (material.aoMap) material.aoMapIntensity = f.occlusionStrength;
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
	const space = spaceOf(node?.type, context);
	const material = new LineBasicMaterial({
		color: part.vertexColors ? 0xffffff : colorIn(space, color),
		vertexColors: Boolean(part.vertexColors),
	});
	return withTransparency(material, node?.fields?.transparency ?? 0, part, space);
}

/**
 * Points: the one place where it is decided how they are lit. Geometry handlers report
 * facts (`normals`: a normal per point; `lit: false`: the node turns lighting off); the
 * loader's pointLighting option asks; the material's X3D rule (x3dPointLighting)
 * decides. Without PointProperties, a texture, the option or density sizes, points are
 * X3D's plain unlit 1 px points (PointsMaterial).
 */
async function pointsMaterial(appearance, materialNode, texture, part, context) {
	const pointProperties = appearance?.fields.pointProperties ?? null;
	const asked = context.options.pointLighting;
	if (pointProperties || asked || texture || part.densitySize) {
		// Loaded only for scenes that need it.
		const { PointPropertiesMaterial, x3dPointLighting } =
			await import('@pointprops/pointprops-material');
		const normals = Boolean(part.normals);
		const { lighting, problem } = x3dPointLighting({
			lighting: part.lit === false ? 'unlit' : asked,
			normals,
			materialType: materialNode?.known ? materialNode.type : null,
		});
		if (problem) context.warn(pointProperties ?? materialNode, problem);
		const nodes = { pointProperties, material: materialNode };
		return PointPropertiesMaterial.fromX3D(
			fieldValues(pointProperties),
			fieldValues(materialNode),
			texture,
			{
				vertexColors: Boolean(part.vertexColors),
				vertexAlpha: Boolean(part.vertexAlpha),
				vertexColorSpace: part.colorSpace ?? 'linear',
				colorSpace: spaceOf(materialNode?.type, context),
				normals,
				lighting,
				densitySize: Boolean(part.densitySize),
				// The material's findings become the load's warnings (positioned; strict throws).
				warn: (message, field, node) => context.warn(nodes[node], message, { field }),
			},
		);
	}
	// X3D points without normals are unlit: emissiveColor (or the Color node), 1 px.
	const emissive = materialNode?.fields?.emissiveColor ?? [1, 1, 1];
	const space = spaceOf(materialNode?.type, context);
	const material = new PointsMaterial({
		size: 1,
		sizeAttenuation: false,
		color: part.vertexColors ? 0xffffff : colorIn(space, emissive),
		vertexColors: Boolean(part.vertexColors),
	});
	return withTransparency(material, materialNode?.fields?.transparency ?? 0, part, space);
}

/** The working space of a material of this X3D type under the loader's colour model. */
const spaceOf = (type, context) => materialSpace(context.options.colorModel, type);

/** Opacity from X3D's transparency; also records the material's working space. */
function withTransparency(material, transparency, part, space) {
	material.userData.colorSpace = space;
	const opacity = 1 - Math.min(1, Math.max(0, transparency || 0));
	material.opacity = opacity;
	material.transparent = opacity < 1 || Boolean(part.vertexAlpha);
	if (material.transparent) material.depthWrite = opacity >= 1;
	return material;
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
