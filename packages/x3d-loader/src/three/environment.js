// The bound Background and Fog where three.js reads them. three.js draws
// `background` and `fog` only of the scene passed to renderer.render(), so a
// loaded scene added to an app's own Scene (`scene.add(result.scene)`, the usual
// way) would lose them. The loaded scene carries them as `background` and `fog`,
// and hands them to the Scene it is added to when that Scene has none of its own;
// `applyEnvironment(scene)` does the same on request, overriding.

/**
 * The Scene that `object` is drawn in: its topmost ancestor, if that is a Scene.
 * @param {import('three').Object3D} object
 * @returns {import('three').Scene | null}
 */
function sceneOf(object) {
	let top = object;
	while (top.parent) top = top.parent;
	return top !== object && /** @type {any} */ (top).isScene ? /** @type {any} */ (top) : null;
}

/**
 * Makes `loaded` (the loader's result scene) pass its background and fog on to the
 * Scene it is added to, directly or below a group already in that Scene, where that
 * Scene has none; they are taken back when it is removed, if still the same.
 * Returns `applyEnvironment(target)`: sets them on `target` whatever it had.
 * @param {import('three').Scene} loaded
 * @returns {(target: import('three').Scene) => import('three').Scene}
 */
export function carryEnvironment(loaded) {
	/** @type {{ scene: import('three').Scene, background: unknown, fog: unknown } | null} */
	let given = null;
	loaded.addEventListener('added', () => {
		const target = sceneOf(loaded);
		if (!target) return;
		const background = target.background ? null : loaded.background;
		const fog = target.fog ? null : loaded.fog;
		if (background) target.background = background;
		if (fog) target.fog = fog;
		given = { scene: target, background, fog };
	});
	loaded.addEventListener('removed', () => {
		if (!given) return;
		const { scene, background, fog } = given;
		if (background && scene.background === background) scene.background = null;
		if (fog && scene.fog === fog) scene.fog = null;
		given = null;
	});
	return (target) => {
		target.background = loaded.background;
		target.fog = loaded.fog;
		return target;
	};
}
