// Appearance → a three.js material per (appearance, kind of geometry part),
// shared by USEs. The Appearance's material node's handler makes it (its
// `material` hook: Material, UnlitMaterial, PhysicalMaterial and
// TwoSidedMaterial in ./handlers/Shape/, or an app's own node, as GLTFLoader's
// plugins give getMaterialType); this module dispatches to it, draws what no
// hook draws — X3D's lines and points (emissiveColor; the PointProperties
// material for points that need it), unlit white faces —, pairs front and back
// faces, and holds the helpers the hooks share. Every material then gets the X3D
// shading patch of its working space (./shading/).
import {
	BackSide,
	DoubleSide,
	FrontSide,
	LineBasicMaterial,
	Matrix3,
	MeshBasicMaterial,
	MeshPhongMaterial,
	NoColorSpace,
	PointsMaterial,
} from 'three';
import { colorIn, materialSpace } from './shading/color-model.js';
import { shadeAsX3D } from './shading/patch.js';

/** The plain field values of a node (own and defaults), for modules that know no X3DNode. */
function fieldValues(node) {
	if (!node?.nodeType) return null;
	const values = { type: node.type };
	for (const name of node.nodeType.fields.keys())
		if (name !== 'metadata') values[name] = node.fields[name];
	return values;
}

/**
 * The material of a Shape's geometry part; one per (appearance, kind of part), shared by USEs.
 * @param {import('../core/node.js').X3DNode | null} appearance
 * @param {import('../../types/index.js').MaterialPart} part  its flags (the geometry is not read)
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
	const request = { appearance, texture };
	const material = await materialOf(materialNode, part, context, request);
	// Back faces: the material's own (TwoSidedMaterial), or X3D 4's Appearance.backMaterial.
	const backNode = appearance?.fields.backMaterial;
	if (
		backNode &&
		part.primitive === 'triangles' &&
		part.solid === false &&
		part.lit !== false &&
		!('backMaterial' in material.userData)
	) {
		const back = await materialOf(backNode, part, context, request);
		back.userData.x3d ??= { type: 'backMaterial' };
		material.userData.backMaterial = back;
	}
	const back = material.userData.backMaterial;
	if (back) {
		// The Shape draws the geometry twice: front faces with this material, back faces with that.
		material.side = FrontSide;
		back.side = BackSide;
	}
	// The colour model's working space, vertex colours and X3D's lighting (./shading/).
	for (const shaded of [material, back]) {
		if (!shaded || shaded.isPointPropertiesMaterial) continue;
		shadeAsX3D(shaded, {
			space: shaded.userData.colorSpace ?? 'linear',
			vertexColorSpace: part.colorSpace ?? 'linear',
			lit: shaded.isMeshPhongMaterial,
			ambientIntensity: shaded.userData.ambientIntensity,
		});
	}
	if (materialNode?.def) material.name = materialNode.def;
	material.userData.x3d = { type: materialNode?.type ?? 'default' };
	return material;
}

/** The material node's hook, or X3D's drawing where it has none or gives none. */
async function materialOf(node, part, context, request) {
	const hook = node ? context.handlerOf(node)?.material : undefined;
	const made = hook ? await hook(node, part, context, request) : null;
	if (made) return made;
	if (part.primitive === 'points') return pointsMaterial(node, part, context, request);
	if (part.primitive === 'lines') return linesMaterial(node, part, context, request);
	if (node && !hook) context.warn(node, `${node.type} is not supported; drawn unlit white`);
	return unlitMaterial(part, [1, 1, 1], request.texture, 0, materialSpaceOf(node, context));
}

/**
 * The `targets` of a material node: these X3D fields, on the three.js materials made
 * with it (the animation component's materialChannels says which property shows each).
 * @returns {Record<string, import('../../types/index.js').AnimationTarget>}
 */
export function materialTargets(...fields) {
	/** @type {import('../../types/index.js').AnimationTarget} */
	const channels = (node, context, animation, field) =>
		animation.materialChannels(node, context, field);
	return Object.fromEntries(fields.map((field) => [field, channels]));
}

/** The working space of a material made with this node under the loader's colour model. */
export const materialSpaceOf = (node, context) =>
	materialSpace(context.options.colorModel, node?.type);

/** Faces in one colour (or the vertex colours), unlit: UnlitMaterial, or any material where lighting is off. */
export function unlitMaterial(part, rgb, map, transparency, space) {
	// With vertex colours the Color node replaces the material's colour (X3D 4, 12.4.4).
	const material = new MeshBasicMaterial({
		...sideAndColors(part),
		map: map ?? null,
		color: part.vertexColors ? 0xffffff : colorIn(space, rgb),
	});
	return withTransparency(material, transparency, part, space);
}

/**
 * X3D's Phong material (Material, or the front or back of a TwoSidedMaterial) as
 * MeshPhongMaterial, lit by X3D's equation: diffuse/specular/emissive, shininess·128,
 * 1 − transparency.
 */
export function phongMaterial(f, map, part, space) {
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

/** Which faces a material draws, and whether it reads vertex colours. */
export const sideAndColors = (part) => ({
	side: part.solid === false ? DoubleSide : FrontSide,
	vertexColors: Boolean(part.vertexColors),
});

const DATA_MAPS = new Set(['normalMap', 'aoMap', 'specularMap', 'metalnessMap', 'roughnessMap']);

/**
 * X3D 4 material textures → three.js maps: `maps` names the three.js map (or maps) of
 * each texture field; `unapplied` the fields drawn without (a warning when set).
 * Colour maps are sRGB; the others hold data.
 * @param {Record<string, string | string[]>} maps
 * @param {string[]} [unapplied]
 */
export async function materialMaps(node, context, maps, unapplied = []) {
	const found = {};
	for (const [field, targets] of Object.entries(maps)) {
		const textureNode = node.fields[field];
		if (!textureNode) continue;
		const texture = await context.texture(textureNode);
		if (!texture) continue;
		for (const target of [targets].flat())
			found[target] = DATA_MAPS.has(target) ? asData(texture) : texture;
	}
	for (const field of unapplied) {
		if (node.fields[field]) context.warn(node, `${field} is not applied`, { field });
	}
	return found;
}

/** A copy of a texture (sharing its image) read as data, not as an sRGB colour. */
function asData(texture) {
	const data = texture.clone();
	data.colorSpace = NoColorSpace;
	return data;
}

/** The material's maps (the Appearance's texture where the material has no colour map) and their strengths. */
export function withMaps(material, maps, texture, f) {
	Object.assign(material, maps, { map: maps.map ?? texture ?? null });
	if (material.normalMap) material.normalScale.set(f.normalScale, f.normalScale);
	if (material.aoMap) material.aoMapIntensity = f.occlusionStrength;
	return material;
}

/** X3D lines without normals are unlit: the Color node's colours, else emissiveColor. */
function linesMaterial(node, part, context, { appearance }) {
	const color = (node?.known && node.fields.emissiveColor) || [1, 1, 1];
	const lineProperties = appearance?.fields.lineProperties;
	if (lineProperties?.fields?.applied && lineProperties.fields.linewidthScaleFactor > 1) {
		context.warn(lineProperties, 'line widths above 1 px are not drawn by WebGL lines', {
			field: 'linewidthScaleFactor',
		});
	}
	const space = materialSpaceOf(node, context);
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
async function pointsMaterial(materialNode, part, context, { appearance, texture }) {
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
				colorSpace: materialSpaceOf(materialNode, context),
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
	const space = materialSpaceOf(materialNode, context);
	const material = new PointsMaterial({
		size: 1,
		sizeAttenuation: false,
		color: part.vertexColors ? 0xffffff : colorIn(space, emissive),
		vertexColors: Boolean(part.vertexColors),
	});
	return withTransparency(material, materialNode?.fields?.transparency ?? 0, part, space);
}

/** Opacity from X3D's transparency; also records the material's working space. */
export function withTransparency(material, transparency, part, space) {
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
