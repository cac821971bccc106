// What the three X3D lights share: colour, intensity, on, shadows, scope, and the
// pass after the build that gathers the lights (with the copies made for USEs),
// and stands in for X3D's per-light ambient term with one AmbientLight.
//
// Units: three.js lights are physical; a Lambert surface (BRDF albedo/π) under a
// light of intensity π looks as X3D's intensity 1, so X3D's i becomes i·π.
// Scope: X3D DirectionalLights (global FALSE) light only their parent group's
// subtree; three.js lights light everything. Scoped lights become global, with a
// warning once per scene where that changes anything (a light not at the root).
import {
	AmbientLight,
	Color,
	ColorKeyframeTrack,
	NumberKeyframeTrack,
	VectorKeyframeTrack,
} from 'three';
import { colorFromX3D } from '../../color.js';
import { documentOrder, isMainScene, rootOf } from '../../scene-graph.js';

/** Sets what every X3D light has and adds the light to the results. */
export function configureLight(light, node, context) {
	const f = node.fields;
	let intensity = f.intensity;
	if (!(intensity >= 0)) {
		context.warn(node, `intensity ${intensity} is below 0; 0 used`, { field: 'intensity' });
		intensity = 0;
	}
	const ambientIntensity = Math.min(1, Math.max(0, f.ambientIntensity || 0));
	light.color.copy(colorFromX3D(f.color));
	light.intensity = intensity * Math.PI;
	light.visible = f.on;
	light.castShadow = f.shadows;
	if (light.shadow) light.shadow.intensity = f.shadowIntensity;
	// intensityScale: three.js intensity per X3D intensity (for animated intensities).
	light.userData.x3d = {
		intensity,
		intensityScale: Math.PI,
		ambientIntensity,
		on: f.on,
		global: f.global,
	};
	if (!f.global && node.parent && node.parent !== context.scene.root) warnScopeOnce(node, context);
	context.shared.lights.push(light);
}

function warnScopeOnce(node, context) {
	if (context.cache.has('x3d:scopedLightWarned')) return;
	context.cache.set('x3d:scopedLightWarned', true);
	context.warn(
		node,
		`global FALSE scopes this light to ${node.parent.label} in X3D; three.js lights the whole scene (so do this scene's other scoped lights)`,
		{ field: 'global' },
	);
}

/** A DirectionalLight's or SpotLight's target, a child of the light at `direction` (so parent transforms turn it). */
export function attachTarget(light, direction, node, context) {
	let [x, y, z] = direction;
	if (!(x * x + y * y + z * z > 0)) {
		context.warn(node, 'direction is the zero vector; 0 0 -1 used', { field: 'direction' });
		[x, y, z] = [0, 0, -1];
	}
	light.target.position.set(x, y, z);
	light.target.userData.x3d = { lightTarget: true };
	light.add(light.target);
}

/** The target child of a built light or of a clone of one (where light.target is a detached copy). */
export const targetOf = (light) =>
	light.children.find((child) => child.userData.x3d?.lightTarget) ?? light.target;

/**
 * The animation targets the three lights share (each handler picks its fields).
 * @type {Record<string, import('../../../../types/index.js').AnimationTarget>}
 */
export const lightTargets = {
	color: (node, context, { objectChannel, toLinear }) =>
		objectChannel(node, context, 'color', ColorKeyframeTrack, { convert: toLinear }),
	intensity: (node, context, { objectChannel, scaledBy }) => {
		// X3D intensity i is three.js intensity i·π, times what attenuation folds in (PointLight.js).
		const channel = objectChannel(node, context, 'intensity', NumberKeyframeTrack);
		channel.convert = scaledBy(channel.objects[0]?.userData.x3d?.intensityScale ?? Math.PI);
		return channel;
	},
	direction: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'position', VectorKeyframeTrack, { objectFor: targetOf }),
	location: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'position', VectorKeyframeTrack),
	radius: (node, context, { objectChannel }) =>
		objectChannel(node, context, 'distance', NumberKeyframeTrack),
};

/**
 * After the main scene is built: the lights inside clones (USE of a light or of a
 * group holding one, Inlines of one URL) join the results with their targets
 * fixed, and X3D's ambient term becomes one AmbientLight at the root.
 *
 * X3D lights a surface with Σ ambientIntensity_light · colour_light ·
 * diffuseColor · ambientIntensity_material. three.js has neither per-light nor
 * per-material ambient terms, so the AmbientLight gets colour·intensity =
 * π · m · Σ ambientIntensity·colour over the lights that are on, with m the
 * Materials' ambientIntensity (0.2 by default; their mean when they differ).
 * Point and spot lights' attenuation and cone do not reach this term.
 */
export function finishLights(context) {
	if (!isMainScene(context) || context.cache.has('x3d:lightsFinished')) return;
	context.cache.set('x3d:lightsFinished', true);
	const lights = context.shared.lights;
	const known = new Set(lights);
	const roots = new Set(lights.map(rootOf));
	for (const root of roots) {
		root.traverse((object) => {
			if (!object.isLight || !object.userData.x3d || object.userData.x3d.ambientFor) return;
			if (object.target) object.target = targetOf(object);
			if (!known.has(object)) {
				known.add(object);
				lights.push(object);
			}
		});
	}
	const rescaled = new Set();
	for (const root of roots) addAmbient(root, context, rescaled);
}

function addAmbient(root, context, rescaled) {
	const sum = new Color(0, 0, 0);
	const term = new Color();
	root.traverse((object) => {
		const x3d = object.userData.x3d;
		if (!object.isLight || !x3d?.ambientIntensity || !x3d.on) return;
		// The light's colour in linear RGB, not its intensity-scaled direct term.
		sum.add(term.copy(object.color).multiplyScalar(x3d.ambientIntensity));
	});
	if (sum.r + sum.g + sum.b === 0) return;
	const materialAmbient = materialAmbientIntensity(context);
	const brightest = Math.max(sum.r, sum.g, sum.b);
	const ambient = new AmbientLight(
		sum.multiplyScalar(1 / brightest),
		brightest * materialAmbient * Math.PI,
	);
	ambient.name = 'X3D ambient';
	ambient.userData.x3d = { type: 'AmbientLight', ambientFor: 'X3D lights', materialAmbient };
	root.add(ambient);
	context.shared.lights.push(ambient);
	// The point material has its own ambientIntensity (X3D's, per material) and
	// multiplies the AmbientLight by it: divide out the mean that light carries.
	root.traverse((object) => {
		const material = object.material;
		if (!material?.isPointPropertiesMaterial || rescaled.has(material) || !(materialAmbient > 0))
			return;
		rescaled.add(material);
		material.ambientIntensity /= materialAmbient;
	});
}

/** The ambientIntensity of the scene's Materials (X3D's default 0.2 when there are none). */
function materialAmbientIntensity(context) {
	let total = 0;
	let count = 0;
	for (const node of documentOrder(context).keys()) {
		if (node.type !== 'Material' && node.type !== 'TwoSidedMaterial') continue;
		total += node.fields.ambientIntensity;
		count++;
	}
	return count ? total / count : 0.2;
}
