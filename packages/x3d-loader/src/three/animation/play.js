// Playing the clips of X3D TimeSensors with an AnimationMixer.
import { LoopOnce, LoopRepeat } from 'three';

/**
 * An AnimationAction per X3D clip, set up as its TimeSensor says: loop TRUE
 * repeats, loop FALSE plays once and holds the last values (X3D's last
 * fraction_changed is 1 and the fields keep it). X3D starts a TimeSensor at its
 * startTime, in seconds since 1970, and an enabled FALSE one never runs; a loaded
 * file has no such clock, so the app decides when to play. The clip's userData
 * keeps loop, enabled, startTime, stopTime, pauseTime, resumeTime and
 * cycleInterval.
 *
 * ```js
 * const mixer = new AnimationMixer(result.scene);
 * playX3DAnimations(mixer, result); // every clip, from its start
 * renderer.setAnimationLoop(() => { mixer.update(clock.getDelta()); renderer.render(result.scene, camera); });
 * ```
 *
 * @param {import('three').AnimationMixer} mixer  its root should hold the result's scene
 * @param {{ animations: import('three').AnimationClip[] } | import('three').AnimationClip[]} result  the load result, or clips
 * @param {{ play?: boolean | 'enabled' }} [options]  play: true (default) plays every clip, 'enabled' only those of enabled TimeSensors, false none
 * @returns {import('three').AnimationAction[]}
 */
export function playX3DAnimations(mixer, result, { play = true } = {}) {
	const clips = Array.isArray(result) ? result : result.animations;
	return clips.map((clip) => {
		const action = mixer.clipAction(clip);
		if (clip.userData?.loop) action.setLoop(LoopRepeat, Infinity);
		else {
			action.setLoop(LoopOnce, 1);
			action.clampWhenFinished = true;
		}
		if (play === true || (play === 'enabled' && clip.userData?.enabled !== false)) action.play();
		return action;
	});
}
