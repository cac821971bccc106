// ROUTEs → AnimationClips. X3D animates by events: TimeSensor.fraction_changed →
// Interpolator.set_fraction, Interpolator.value_changed → Node.field. Each
// TimeSensor becomes one clip of duration cycleInterval (named by its DEF),
// holding a track for every field its interpolators reach, on every Object3D
// built for the field's node. Keys, fractions of the cycle, become times
// key·cycleInterval. Routes that are not such a chain are reported, by ROUTE.
import { AnimationClip, InterpolateDiscrete } from 'three';
import { bindTarget } from './targets.js';
import { documentOrder } from '../scene-graph.js';
import { NOT_EXECUTED } from '../BuildContext.js';

/** set_translation, translation_changed and translation all name the field translation (any case). */
const eventField = (name) =>
	name
		.toLowerCase()
		.replace(/^set_/, '')
		.replace(/_changed$/, '');

/** The scene's ROUTEs as animation clips in context.shared.animations. */
export async function buildAnimations(context) {
	context.routesHandled = true;
	const { routes, defs } = context.scene;
	if (routes.length === 0) return;
	const drivers = new Map(); // interpolator → TimeSensors that drive it
	const outputs = []; // interpolator → field routes
	for (const route of routes) {
		const from = defs.get(route.fromNode);
		const to = defs.get(route.toNode);
		if (!from || !to) {
			warnRoute(context, route, `no node is DEF'd "${from ? route.toNode : route.fromNode}"`);
			continue;
		}
		const fromField = eventField(route.fromField);
		const toField = eventField(route.toField);
		const toInterpolator = Boolean(context.handlerOf(to)?.keyframes);
		if (
			from.type === 'TimeSensor' &&
			fromField === 'fraction' &&
			toInterpolator &&
			toField === 'fraction'
		) {
			if (!drivers.has(to)) drivers.set(to, new Set());
			drivers.get(to).add(from);
		} else if (context.handlerOf(from)?.keyframes && fromField === 'value' && !toInterpolator) {
			outputs.push({ route, interpolator: from, target: to, field: toField });
		} else {
			warnRoute(context, route, unsupportedReason(route, from, to, toInterpolator));
		}
	}
	const clips = new Map(); // TimeSensor → { tracks, names }
	const keyframes = new Map();
	for (const output of outputs) {
		const { route, interpolator, target } = output;
		const sensors = drivers.get(interpolator);
		if (!sensors) {
			warnRoute(
				context,
				route,
				`${interpolator.label} is not driven by a TimeSensor's fraction_changed; not animated`,
			);
			continue;
		}
		const binding = bindRoute(context, output);
		if (typeof binding === 'string') {
			warnRoute(context, route, binding);
			continue;
		}
		if (!keyframes.has(interpolator))
			keyframes.set(interpolator, context.handlerOf(interpolator).keyframes(interpolator, context));
		const frames = keyframes.get(interpolator);
		if (!frames) continue;
		const source = { interpolator, warn: (message) => warnRoute(context, route, message) };
		for (const sensor of sensors) {
			if (!clips.has(sensor)) clips.set(sensor, { tracks: [], names: new Set() });
			const clip = clips.get(sensor);
			for (const track of await binding.tracks(frames, cycleInterval(sensor, context), source)) {
				if (frames.discrete) track.setInterpolation(InterpolateDiscrete);
				if (!finiteTrack(track)) {
					// Keys × cycleInterval beyond single precision (three.js keeps times in float32).
					warnRoute(
						context,
						route,
						`key × cycleInterval (${cycleInterval(sensor, context)} s) is not a finite single-precision time; not animated`,
					);
					break;
				}
				if (clip.names.has(track.name)) {
					warnRoute(
						context,
						route,
						`${target.label}.${output.field} is already animated by ${sensor.label}; this ROUTE is ignored`,
					);
					break;
				}
				clip.names.add(track.name);
				clip.tracks.push(track);
			}
		}
	}
	const order = documentOrder(context);
	const sensors = [...clips.keys()]
		.filter((sensor) => clips.get(sensor).tracks.length > 0)
		.sort((a, b) => (order.get(a) ?? 0) - (order.get(b) ?? 0));
	for (const sensor of sensors) {
		const clip = new AnimationClip(
			sensor.def || 'TimeSensor',
			cycleInterval(sensor, context),
			clips.get(sensor).tracks,
		);
		clip.userData = timeSensorData(sensor, context);
		context.shared.animations.push(clip);
	}
}

/** The target's declared field and a binding for it, or why there is none. */
function bindRoute(context, { interpolator, target, field }) {
	if (!target.known) return `${target.type} is not a known node type`;
	const declared = target.nodeType.field(field);
	if (!declared) return `${target.type} has no field ${field}`;
	const valueType = context.handlerOf(interpolator).valueType;
	if (declared.type !== valueType)
		return `${interpolator.type} gives ${valueType}, ${target.type}.${declared.name} is ${declared.type}`;
	return bindTarget(context, target, declared.name);
}

function unsupportedReason(route, from, to, toInterpolator) {
	if (from.type === 'TimeSensor') {
		if (eventField(route.fromField) !== 'fraction')
			return `TimeSensor.${route.fromField} is not turned into an animation (only fraction_changed)`;
		return `TimeSensor.fraction_changed drives interpolators, not ${to.type}.${route.toField}`;
	}
	if (NOT_EXECUTED.test(from.type)) return `${from.type} is not executed by this loader`;
	if (!from.known) return `${from.type} is not a known node type`;
	if (toInterpolator) return `only a TimeSensor's fraction_changed drives ${to.type} here`;
	if (to.type === 'TimeSensor')
		return `TimeSensor.${route.toField} is not set by events here: the app starts the clip`;
	return `only TimeSensor → interpolator → field chains become animations`;
}

function warnRoute(context, route, message) {
	context.warn(
		null,
		`ROUTE ${route.fromNode}.${route.fromField} TO ${route.toNode}.${route.toField}: ${message}`,
		route.source,
	);
}

const cycleIntervals = new WeakMap(); // TimeSensor → seconds, checked once

/** Smallest positive normal float32: shorter cycles vanish in three.js's float32 key times. */
const MIN_CYCLE = 1.1754943508222875e-38;

function cycleInterval(sensor, context) {
	if (!cycleIntervals.has(sensor)) {
		// Above 0 by its declared range; three.js's clips also need it in single precision.
		let value = sensor.fields.cycleInterval;
		if (!(value >= MIN_CYCLE && Number.isFinite(Math.fround(value)))) {
			context.warn(
				sensor,
				`cycleInterval ${value} s is not a single-precision duration three.js can play; 1 s used`,
				{ field: 'cycleInterval' },
			);
			value = 1;
		}
		cycleIntervals.set(sensor, value);
	}
	return cycleIntervals.get(sensor);
}

function finiteTrack(track) {
	for (const array of [track.times, track.values])
		for (let i = 0; i < array.length; i++) if (!Number.isFinite(array[i])) return false;
	// Equal times everywhere leave interpolation nothing to divide by.
	return track.times.length < 2 || track.times[track.times.length - 1] > track.times[0];
}

/** What the app needs to play the clip the X3D way (see playX3DAnimations). */
function timeSensorData(sensor, context) {
	const f = sensor.fields;
	return {
		type: 'TimeSensor',
		def: sensor.def,
		description: f.description,
		cycleInterval: cycleInterval(sensor, context),
		loop: f.loop,
		enabled: f.enabled,
		startTime: f.startTime,
		stopTime: f.stopTime,
		pauseTime: f.pauseTime,
		resumeTime: f.resumeTime,
	};
}
