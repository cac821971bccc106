// The viewer's point-cloud tools in the built app: colour by elevation with its
// legend, eye-dome lighting, measuring a distance between two clicked points
// (GPU picks, float64), and a clipping box that hides points from view and from
// measuring.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Pixels } from '@pointprops/test/harness';
import { openViewer } from '../support/viewer-page.js';

let viewer;
beforeAll(async () => {
	// Wide enough that the GUI panel (right) leaves much of the cloud to click on.
	viewer = await openViewer({ width: 720, height: 400 });
	await viewer.set('viewpoint', '2: Above the field');
});
afterAll(() => viewer?.close());

const read = async () => new Pixels(await viewer.read());
const differing = (a, b) => {
	let n = 0;
	for (let i = 0; i < a.data.length; i += 4)
		if ([0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > 2)) n++;
	return n;
};

/** Pixels the points make: the view with and without them. */
async function cloudPixels() {
	const shown = await read();
	await viewer.page.evaluate(() =>
		window.viewer.view.scene.traverse(
			(o) => o.isPoints && !o.userData.measurement && (o.visible = !o.visible),
		),
	);
	const hidden = await read();
	await viewer.page.evaluate(() =>
		window.viewer.view.scene.traverse(
			(o) => o.isPoints && !o.userData.measurement && (o.visible = !o.visible),
		),
	);
	const pixels = [];
	for (const { x, y } of shown.where((rgba, x, y) =>
		rgba.slice(0, 3).some((c, k) => Math.abs(c - hidden.at(x, y)[k]) > 8),
	))
		pixels.push([x, y]);
	return pixels;
}

describe('viewer tools', () => {
	it('colours by elevation with a gradient legend, and back', async () => {
		const before = await read();
		await viewer.set('colour by', 'elevation');
		const elevation = await read();
		expect(differing(before, elevation)).toBeGreaterThan(1000);
		const legend = await viewer.page.evaluate(
			() => document.querySelector('.tools-legend').textContent,
		);
		expect(legend).toMatch(/elevation \(y\)/);
		await viewer.set('colour by', 'color');
		expect(differing(before, await read())).toBe(0);
		expect(viewer.errors).toEqual([]);
	});

	it('eye-dome lighting changes the picture, and off restores it', async () => {
		const before = await read();
		await viewer.set('EDL on', true);
		const lit = await read();
		expect(differing(before, lit)).toBeGreaterThan(200);
		await viewer.set('EDL on', false);
		expect(differing(before, await read())).toBe(0);
	});

	it('measures the distance between two clicked points in float64, labelled', async () => {
		await viewer.set('click to measure', 'distance');
		// Cloud pixels the canvas receives clicks on (not under the GUI, the legend or the stats).
		const cloud = await viewer.page.evaluate(
			(pixels) =>
				pixels.filter(
					([x, y]) => document.elementFromPoint(x + 0.5, y + 0.5)?.tagName === 'CANVAS',
				),
			await cloudPixels(),
		);
		expect(cloud.length).toBeGreaterThan(100);
		const [a, b] = [cloud[Math.floor(cloud.length * 0.2)], cloud[Math.floor(cloud.length * 0.8)]];
		for (const [x, y] of [a, b]) await viewer.page.mouse.click(x + 0.5, y + 0.5);
		const state = await viewer.page.evaluate(() => {
			const { measurement } = window.viewer.gui.tools;
			return {
				hits: measurement.hits.map((h) => ({ kind: h.kind, position: h.position.toArray() })),
				label: document.querySelector('.tools-label').textContent,
				hidden: document.querySelector('.tools-label').hidden,
			};
		});
		expect(state.hits.map((h) => h.kind)).toEqual(['point', 'point']);
		const [p, q] = state.hits.map((h) => h.position);
		const distance = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
		expect(distance).toBeGreaterThan(1);
		expect(state.hidden).toBe(false);
		expect(state.label).toBe(`distance ${distance.toFixed(3)} m`);
	});

	it('a clipping box hides points from view and from measuring', async () => {
		await viewer.page.evaluate(() => window.viewer.gui.tools.measurement.clear());
		const all = await cloudPixels();
		await viewer.set('x to', 0.5);
		await viewer.set('clip', true);
		const clipped = await cloudPixels();
		expect(clipped.length).toBeLessThan(0.8 * all.length);
		expect(clipped.length).toBeGreaterThan(0.1 * all.length);
		// A pixel that showed points before and shows none now: clicking it measures nothing.
		const kept = new Set(clipped.map(([x, y]) => `${x},${y}`));
		const gone = all.filter(
			([x, y]) =>
				![-4, 0, 4].some((dx) => [-4, 0, 4].some((dy) => kept.has(`${x + dx},${y + dy}`))),
		);
		expect(gone.length).toBeGreaterThan(10);
		const [x, y] = gone[Math.floor(gone.length / 2)];
		const hit = await viewer.page.evaluate(
			([px, py]) => {
				const tools = window.viewer.gui.tools;
				const result = tools.picker.pick(
					window.viewer.view.scene,
					window.viewer.view.camera,
					px + 0.5,
					py + 0.5,
				);
				return result && result.kind === 'point' ? tools.clipping.keeps(result.position) : null;
			},
			[x, y],
		);
		// Nothing, a mesh, or a point the box keeps: never a clipped point.
		expect(hit === null || hit === true).toBe(true);
		await viewer.set('clip', false);
		expect(viewer.errors).toEqual([]);
	});
});
