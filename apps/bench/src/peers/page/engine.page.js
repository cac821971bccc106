// The peer pages of X3DOM and X_ITE (test/harness/engines.js writes their HTML).
// This script runs right after the engine's and before it draws: it hooks the
// engine's end of frame to catch the first frame that shows the cloud, then gives
// the driver a synchronous frame of the engine's own:
// - X3DOM: X3DCanvas.tick, what its requestAnimationFrame loop calls (advance
//   time, render, exitFrame), after Transform.updateField('translation');
// - X_ITE: the browser's own frame callback (events, camera, display, blit), the
//   one it hands to requestAnimationFrame, taken by swapping its session (the hook
//   X_ITE has for WebXR) for one moment; the Transform's translation is set by SAI.
import { config, createDriver } from './driver.js';

const driver = createDriver();
const TRANSFORM = 'vp0Trans';

function x3domAdapter() {
	const { x3dom } = window;
	let canvas = null;
	let handedOver = false;
	const adapter = {
		gl: () => canvas.gl.ctx3d,
		setTranslation(translation) {
			// The scene comes in an Inline with nameSpaceName "peer" and mapDEFToID.
			const node = document.getElementById(`peer__${TRANSFORM}`)?._x3domNode;
			if (!node) throw new Error(`peers: X3DOM has no Transform ${TRANSFORM}`);
			node.updateField('translation', translation.join(' '));
		},
		render() {
			canvas.doc.needRender = true;
			canvas.tick(performance.now());
		},
		describe: () => ({
			engine: `X3DOM ${x3dom.about.version}`,
			gammaCorrection: canvas.doc._scene.getEnvironment()._vf.gammaCorrectionDefault,
		}),
	};
	const exitFrame = x3dom.Runtime.prototype.exitFrame;
	x3dom.Runtime.prototype.exitFrame = function (...args) {
		exitFrame.apply(this, args);
		canvas = this.canvas;
		if (!handedOver && driver.frameEnded(adapter.gl())) {
			handedOver = true;
			driver.ready(adapter);
		}
	};
}

function xiteAdapter() {
	const { X3D } = window;
	const browser = X3D.getBrowser(document.querySelector('x3d-canvas'));
	let drawn = false;
	let handedOver = false;
	let traverse = null;
	const adapter = {
		gl: () => browser.getContext(),
		setTranslation(translation) {
			const node = browser.currentScene.getNamedNode(TRANSFORM);
			node.translation = new X3D.SFVec3f(...translation);
		},
		render() {
			drawn = false;
			traverse(performance.now());
			if (!drawn) throw new Error('peers: X_ITE skipped a frame');
		},
		describe: () => ({
			engine: `X_ITE ${X3D.getBrowser().version ?? ''}`.trim(),
			multisampling: browser.getRenderingProperty('Multisampling'),
			contentScale: browser.getRenderingProperty('ContentScale'),
			colorSpace: browser.getBrowserOption('ColorSpace'),
		}),
	};
	function takeFrameCallback() {
		let callback = null;
		browser.setSession({
			requestAnimationFrame: (frame) => ((callback = frame), 0),
			cancelAnimationFrame() {},
		});
		browser.setSession(window);
		if (!callback) throw new Error('peers: X_ITE did not hand over its frame callback');
		// Frames on demand come closer together than its frame-rate cap (80 fps) allows.
		browser.setBrowserOption('MaximumFrameRate', 1e6);
		return callback;
	}
	browser._endEvents.addFieldCallback('pointprops-peers', () => {
		drawn = true;
		if (!handedOver && driver.frameEnded(adapter.gl())) {
			handedOver = true;
			// Not inside X_ITE's own frame: hand over after it.
			setTimeout(() => {
				traverse = takeFrameCallback();
				driver.ready(adapter);
			});
		}
	});
}

try {
	if (config.engine === 'x3dom') x3domAdapter();
	else if (config.engine === 'x_ite') xiteAdapter();
	else throw new Error(`peers: no engine ${config.engine}`);
} catch (error) {
	driver.fail(error);
}
