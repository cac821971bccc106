// Browser-side half of the harness, imported by page scripts under test/browser/pages.
// A page script calls expose({ name: fn, ... }); tests run them with harness.call(name, ...args).
import * as THREE from 'three';

import { toBase64 } from './expose.js';

export { expose, toBase64 } from './expose.js';

let shared;

/**
 * One WebGLRenderer per page, resized on demand. No antialiasing, so pixels are
 * deterministic; the drawing buffer is preserved for readPixels.
 */
export function getRenderer({ width = 64, height = 64, pixelRatio = 1 } = {}) {
	if (!shared) {
		const canvas = document.createElement('canvas');
		document.body.appendChild(canvas);
		shared = new THREE.WebGLRenderer({
			canvas,
			antialias: false,
			preserveDrawingBuffer: true,
			alpha: false,
		});
	}
	shared.setPixelRatio(pixelRatio);
	shared.setSize(width, height, true);
	return shared;
}

/**
 * Renders once and reads the default framebuffer back, top row first.
 * @returns {{ width: number, height: number, data: string }} RGBA8 as base64
 */
export function renderAndRead(renderer, scene, camera) {
	renderer.render(scene, camera);
	return readPixels(renderer);
}

export function readPixels(renderer) {
	const gl = renderer.getContext();
	const width = gl.drawingBufferWidth;
	const height = gl.drawingBufferHeight;
	const bottomUp = new Uint8Array(width * height * 4);
	gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
	const topDown = new Uint8Array(bottomUp.length);
	const row = width * 4;
	for (let y = 0; y < height; y++) {
		topDown.set(bottomUp.subarray((height - 1 - y) * row, (height - y) * row), y * row);
	}
	return { width, height, data: toBase64(topDown) };
}

/** The canvas as a PNG data URL, for saving failing renders. */
export function canvasPng(renderer) {
	return renderer.domElement.toDataURL('image/png');
}
