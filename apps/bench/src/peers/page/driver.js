// The part of every peer page that is the same for all engines: when the first
// frame showing the cloud appeared, frame times as the bench measures them
// (page/frame-timer.js), and whole frames for the image comparison. An engine
// adapter gives the driver its WebGL context, a way to move the camera, and a
// call that draws one whole frame of the engine synchronously.
import { expose, toBase64 } from '../../../../../test/harness/expose.js';
import { createFrameTimer } from '../../page/frame-timer.js';
import { translationAt } from '../../scene.js';

/** The page's settings, written into the page by peers/pages.js. */
export const config = window.PEER;

/** Does a frame (RGBA8) have a pixel whose colour is not the background's (black)? */
export function showsCloud(frame) {
	for (let i = 0; i < frame.length; i += 4) {
		if (frame[i] || frame[i + 1] || frame[i + 2]) return true;
	}
	return false;
}

/**
 * @typedef {object} EngineAdapter
 * @property {() => WebGL2RenderingContext} gl
 * @property {(translation: number[]) => void} setTranslation  the Viewpoint's Transform
 * @property {() => void} render  one whole frame of the engine, now
 * @property {() => object} [describe]  facts about the engine's setup for the report
 */

/**
 * Starts the driver. The adapter (or the engine's end-of-frame hook) calls
 * `frameEnded()` after each frame it draws until the cloud shows; `ready(adapter)`
 * hands over the adapter once the engine can draw on demand.
 */
export function createDriver() {
	let adapter = null;
	let frames = null;
	let shownAt = null;
	let resolveShown;
	let rejectShown;
	const shown = new Promise((resolve, reject) => {
		resolveShown = resolve;
		rejectShown = reject;
	});
	let resolveReady;
	const ready = new Promise((resolve) => (resolveReady = resolve));

	const renderAt = (time) => {
		adapter.setTranslation(translationAt(config.path, time));
		adapter.render();
	};

	expose({
		/** Waits for the first frame with the cloud: { loadMs (from navigation start), … }. */
		async loaded() {
			await shown;
			await ready;
			const gl = adapter.gl();
			return {
				loadMs: shownAt,
				drawingBuffer: [gl.drawingBufferWidth, gl.drawingBufferHeight],
				antialias: gl.getContextAttributes().antialias,
				...adapter.describe?.(),
			};
		},
		/** Frame times at `times` (the first frame dropped), as the sweep's. */
		measure: ({ times }) => frames.timeFrames(renderAt, times),
		/** Whole frames at `times`, bottom row first, base64. */
		frames({ times }) {
			return times.map((time) => {
				renderAt(time);
				return toBase64(frames.readFrame());
			});
		},
	});

	return {
		/**
		 * Checks the frame just drawn into `gl`; the first one with the cloud ends the
		 * load. Returns whether the cloud has shown.
		 */
		frameEnded(gl) {
			if (shownAt != null) return true;
			frames ??= createFrameTimer(gl);
			if (showsCloud(frames.readFrame())) {
				shownAt = performance.now();
				resolveShown();
			}
			return shownAt != null;
		},
		fail: (error) => rejectShown(error),
		ready(engineAdapter) {
			adapter = engineAdapter;
			frames ??= createFrameTimer(adapter.gl());
			resolveReady();
		},
	};
}
