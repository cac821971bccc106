// The viewer app, built with Vite as `pnpm build` builds it, in headless Chromium:
// the default scene (the Autzen LiDAR cloud beside meshes) is drawn where the
// scene file puts it, the GUI has the PointProperties controls and moving them
// changes the picture, dropped files with companions, warnings and errors
// reach the page, and point octrees stream (x3d-pack's output of a real survey
// opened by ?url=).
import { copyFile, mkdtemp, readFile, rm } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchBrowser, Pixels, startServer } from '@pointprops/test/harness';
import { pack } from '@pointprops/x3d-pack';
import { packPlane } from '../support/octree-clouds.js';

const VIEWER_DIR = fileURLToPath(new URL('../../apps/viewer/', import.meta.url));
const WIDTH = 320;
const HEIGHT = 240;

// The Autzen survey's extent (LAS header, feet; test/fixtures/binary/autzen).
const CLOUD_MIN = [636001.76, 848935.2, 406.26];
const CLOUD_MAX = [637179.22, 849497.9, 520.51];

let outDir;
let server;
let launched;
let page;
const pageErrors = [];

beforeAll(async () => {
	// vite is the viewer's devDependency: resolve it from there.
	const vitePath = createRequire(join(VIEWER_DIR, 'package.json')).resolve('vite');
	const { build } = await import(pathToFileURL(vitePath).href);
	outDir = await mkdtemp(join(tmpdir(), 'pointprops-viewer-'));
	await build({
		root: VIEWER_DIR,
		configFile: join(VIEWER_DIR, 'vite.config.js'),
		logLevel: 'warn',
		build: { outDir, emptyOutDir: true },
	});
	server = await startServer({
		root: outDir,
		html: await readFile(join(outDir, 'index.html'), 'utf8'),
	});
	launched = await launchBrowser();
	page = await launched.browser.newPage();
	page.on('pageerror', (error) => pageErrors.push(String(error?.stack ?? error)));
	await page.setViewport({ width: WIDTH, height: HEIGHT });
	await page.goto(server.url, { waitUntil: 'load' });
	await page.waitForFunction(() => window.viewerReady === true, { timeout: 60_000 });
});

afterAll(async () => {
	await launched?.close();
	await server?.close();
	if (outDir) await rm(outDir, { recursive: true, force: true });
});

/** Renders the view now and reads the canvas back, top row first (runs in the page). */
function renderAndReadCanvas() {
	const { view } = window.viewer;
	view.render();
	const gl = view.renderer.getContext();
	const width = gl.drawingBufferWidth;
	const height = gl.drawingBufferHeight;
	const bottomUp = new Uint8Array(width * height * 4);
	gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
	let binary = '';
	for (let y = height - 1; y >= 0; y--)
		binary += String.fromCharCode(...bottomUp.subarray(y * width * 4, (y + 1) * width * 4));
	return { width, height, data: btoa(binary) };
}

/** The view with the scene's point clouds shown and hidden: the pixels the points make. */
async function cloudPixels() {
	const shown = new Pixels(await page.evaluate(renderAndReadCanvas));
	await page.evaluate(() =>
		window.viewer.view.scene.traverse((o) => o.isPoints && (o.visible = !o.visible)),
	);
	const hidden = new Pixels(await page.evaluate(renderAndReadCanvas));
	await page.evaluate(() =>
		window.viewer.view.scene.traverse((o) => o.isPoints && (o.visible = !o.visible)),
	);
	const changed = [];
	for (let i = 0; i < shown.data.length; i += 4) {
		const differs = [0, 1, 2].some((c) => Math.abs(shown.data[i + c] - hidden.data[i + c]) > 2);
		if (differs) changed.push({ x: (i / 4) % shown.width, y: Math.floor(i / 4 / shown.width) });
	}
	return changed;
}

/** Moves a lil-gui controller, found by its label, as a user would: types a number, picks an option, ticks a box. */
function setControl(name, value) {
	return page.evaluate(
		(label, newValue) => {
			const row = [...document.querySelectorAll('.lil-controller')].find(
				(controller) => controller.querySelector('.lil-name')?.textContent === label,
			);
			if (!row) throw new Error(`no control named ${label}`);
			const select = row.querySelector('select');
			if (select) {
				select.selectedIndex = [...select.options].findIndex((o) => o.textContent === newValue);
				if (select.selectedIndex < 0) throw new Error(`${label} has no option ${newValue}`);
				select.dispatchEvent(new Event('change'));
				return;
			}
			const input = row.querySelector('input');
			if (input.type === 'checkbox') {
				input.checked = newValue;
				input.dispatchEvent(new Event('change'));
				return;
			}
			input.value = String(newValue);
			input.dispatchEvent(new Event('input'));
		},
		name,
		value,
	);
}

describe('viewer app', () => {
	it('loads the default scene without warnings: points and meshes', async () => {
		const state = await page.evaluate(() => ({
			error: window.viewerError ?? null,
			warnings: window.viewer.result.warnings.map(String),
			stats: window.viewer.result.stats,
			info: document.getElementById('info').textContent,
			warningsHidden: document.getElementById('warnings').hidden,
		}));
		expect(state.error).toBeNull();
		expect(state.warnings).toEqual([]);
		expect(state.warningsHidden).toBe(true);
		expect(state.stats.points).toBe(110_000);
		expect(state.stats.triangles).toBeGreaterThan(100); // Box, Sphere, Cone
		expect(state.info).toContain('110,000 points');
		expect(pageErrors).toEqual([]);
	});

	it('draws the cloud where the scene file projects it', async () => {
		const scene = await readFile(join(VIEWER_DIR, 'scenes/default.x3d'), 'utf8');
		const expected = projectedCloudRectangle(scene, WIDTH, HEIGHT);
		const changed = await cloudPixels();
		const margin = 3; // half the largest splat at this distance, and rounding
		const inside = changed.filter(
			({ x, y }) =>
				x >= expected.minX - margin &&
				x <= expected.maxX + margin &&
				y >= expected.minY - margin &&
				y <= expected.maxY + margin,
		);
		const area = (expected.maxX - expected.minX) * (expected.maxY - expected.minY);
		expect(area).toBeGreaterThan(2000); // the cloud is well in view
		expect(inside.length / changed.length).toBeGreaterThan(0.99);
		// The points reach most of the way from the box's far top edge to its near bottom one
		// (a wrong field of view would shrink or grow the picture by the aspect, 4/3).
		const rows = changed.map(({ y }) => y);
		const height = Math.max(...rows) - Math.min(...rows);
		expect(height).toBeGreaterThan(0.75 * (expected.maxY - expected.minY));
		// An oblique box's outline fills part of its rectangle; 110,000 points cover most of that.
		expect(changed.length).toBeGreaterThan(0.3 * area);
	});

	it('has a control for every PointProperties and lighting parameter', async () => {
		const labels = await page.evaluate(() =>
			[...document.querySelectorAll('.lil-controller .lil-name')].map((n) => n.textContent),
		);
		for (const label of [
			'pointSizeScaleFactor',
			'pointSizeMinValue',
			'pointSizeMaxValue',
			'attenuation a',
			'attenuation b',
			'attenuation c',
			'lighting',
			'shape',
			'sphere depth',
			'headlight',
			'direction x',
			'intensity',
			'ambient intensity',
			'emissive',
			'specular',
			'shininess',
			'ambientIntensity',
			'opacity',
			'viewpoint',
			'pixel ratio',
			'background',
		])
			expect(labels).toContain(label);
		expect(labels.some((label) => label.startsWith('colorMode'))).toBe(true);
	});

	it('draws bigger points when pointSizeMaxValue or pointSizeScaleFactor go up through the GUI', async () => {
		// From above the field the points are sparse at 1 px, so a bigger splat lights more pixels.
		await setControl('viewpoint', '2: Above the field');
		await setControl('pointSizeMaxValue', 1);
		const onePixel = (await cloudPixels()).length;
		await setControl('pointSizeMaxValue', 6);
		const sixPixels = (await cloudPixels()).length;
		// 2000 / (1 + r) exceeds 1 everywhere in view: clamped at max, 1 px and then 6 px.
		expect(sixPixels).toBeGreaterThan(2 * onePixel);
		await setControl('pointSizeScaleFactor', 1);
		// 1 / (1 + r) < 1 px: clamped up to pointSizeMinValue 1 again, the same picture.
		const scaleOne = (await cloudPixels()).length;
		expect(scaleOne).toBe(onePixel);
		const material = await page.evaluate(() => {
			let found;
			window.viewer.view.scene.traverse(
				(o) => o.material?.isPointPropertiesMaterial && (found = o.material),
			);
			return { scale: found.pointSizeScaleFactor, max: found.pointSizeMaxValue };
		});
		expect(material).toEqual({ scale: 1, max: 6 });
	});

	it('flies the animated Viewpoint while playing and holds it when paused', async () => {
		await setControl('viewpoint', '4: Flight along the diagonal (animated)');
		const position = () => page.evaluate(() => window.viewer.view.camera.position.toArray());
		const wait = () => page.evaluate(() => new Promise((done) => setTimeout(done, 400)));
		const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
		const start = await position();
		await wait();
		// The flight covers the box's 1,300 ft diagonal in 10 s: 400 ms and more are tens of feet.
		expect(distance(await position(), start)).toBeGreaterThan(10);
		await setControl('play 1 animation', false);
		const paused = await position();
		await wait();
		expect(distance(await position(), paused)).toBeLessThan(1e-6); // OrbitControls rounding only
		await setControl('play 1 animation', true);
	});

	it('loads dropped files with their companions and lists the warnings with file:line:column', async () => {
		const shown = await page.evaluate(async () => {
			const main = `<X3D><Scene>\n<Inline url="parts/part.x3d"/>\n</Scene></X3D>`;
			const part = `<X3D><Scene>\n<Shape><Box size="1 2"/></Shape>\n</Scene></X3D>`;
			await window.viewer.openFiles([
				{ file: new File([main], 'main.x3d'), path: 'drop/main.x3d' },
				{ file: new File([part], 'part.x3d'), path: 'drop/parts/part.x3d' },
			]);
			const panel = document.getElementById('warnings');
			return {
				triangles: window.viewer.result.stats.triangles,
				hidden: panel.hidden,
				summary: panel.querySelector('summary').textContent,
				items: [...panel.querySelectorAll('li')].map((li) => li.textContent),
			};
		});
		expect(shown.triangles).toBe(12); // the Inline's Box, found among the dropped files
		expect(shown.hidden).toBe(false);
		expect(shown.summary).toBe('1 loading warning');
		expect(shown.items).toHaveLength(1);
		expect(shown.items[0]).toMatch(/^drop\/parts\/part\.x3d:2:8: Box .*field size/);
	});

	it('loads files dropped on the page, finding an Inline among them by its file name', async () => {
		const shown = await page.evaluate(async () => {
			const dropped = new DataTransfer();
			const main = '<X3D><Scene><Inline url="parts/part.x3d"/></Scene></X3D>';
			const part = '<X3D><Scene><Shape><Sphere/></Shape></Scene></X3D>';
			dropped.items.add(new File([main], 'main.x3d'));
			dropped.items.add(new File([part], 'part.x3d'));
			dispatchEvent(new DragEvent('dragover', { dataTransfer: dropped, cancelable: true }));
			const overlay = !document.getElementById('drop-zone').hidden;
			const loaded = new Promise((done) => {
				const info = document.getElementById('info');
				new MutationObserver(() => info.textContent.startsWith('main.x3d:') && done()).observe(
					info,
					{ childList: true },
				);
			});
			dispatchEvent(new DragEvent('drop', { dataTransfer: dropped, cancelable: true }));
			await loaded;
			return {
				overlay,
				overlayAfter: !document.getElementById('drop-zone').hidden,
				shapes: window.viewer.result.stats.shapes,
				warnings: window.viewer.result.warnings.length,
			};
		});
		expect(shown).toEqual({ overlay: true, overlayAfter: false, shapes: 1, warnings: 0 });
	});

	it('streams a point octree: a budget slider, and points shown / loaded / total in the status line', async () => {
		await packPlane(join(outDir, 'stream'), 30000, { seed: 9 }, { name: 'plane' });
		await page.evaluate(() => window.viewer.openURL('stream/plane.x3d'));
		const status = () => page.evaluate(() => document.getElementById('info').textContent);
		await page.waitForFunction(
			() => /loaded for this view/.test(document.getElementById('info').textContent),
			{ timeout: 60_000 },
		);
		const [, shown, loaded] = (await status())
			.match(/points ([\d,]+) shown \/ ([\d,]+) loaded \(\d+ %\) \/ 30,000 total/)
			.map((n) => Number(String(n).replace(/,/g, '')));
		expect(shown).toBeGreaterThan(1000);
		expect(loaded).toBeGreaterThanOrEqual(shown);
		const labels = await page.evaluate(() =>
			[...document.querySelectorAll('.lil-controller .lil-name')].map((n) => n.textContent),
		);
		expect(labels).toEqual(expect.arrayContaining(['points (millions)', 'sizes follow density']));
		await setControl('points (millions)', 0.001);
		await page.waitForFunction(
			() => /points 1,000 shown/.test(document.getElementById('info').textContent),
			{ timeout: 20_000 },
		);
		const cloud = await page.evaluate(() => {
			const [first] = window.viewer.result.pointClouds;
			return { budget: first.pointBudget, density: first.densitySize };
		});
		expect(cloud).toEqual({ budget: 1000, density: true });
		expect(pageErrors).toEqual([]);
	});

	it('opens an x3d-pack output of a real survey from ?url= and streams it', async () => {
		const survey = join(outDir, 'autzen_trim.laz');
		await copyFile(
			fileURLToPath(new URL('../fixtures/las/autzen_trim.laz', import.meta.url)),
			survey,
		);
		await pack(survey, { output: join(outDir, 'packed'), workers: 1 });
		const opened = await launched.browser.newPage();
		const errors = [];
		opened.on('pageerror', (error) => errors.push(String(error?.stack ?? error)));
		try {
			await opened.setViewport({ width: WIDTH, height: HEIGHT });
			await opened.goto(`${server.url}?url=packed/autzen_trim.x3d`, { waitUntil: 'load' });
			await opened.waitForFunction(() => window.viewerReady === true, { timeout: 60_000 });
			expect(await opened.evaluate(() => window.viewerError ?? null)).toBe(null);
			await opened.waitForFunction(
				() => /loaded for this view/.test(document.getElementById('info').textContent),
				{ timeout: 60_000 },
			);
			const status = await opened.evaluate(() => document.getElementById('info').textContent);
			const [, shown] = status
				.match(/points ([\d,]+) shown \/ [\d,]+ loaded \(\d+ %\) \/ 110,000 total/)
				.map((n) => Number(String(n).replace(/,/g, '')));
			expect(shown).toBeGreaterThan(1000);
			// The cloud's pixels: the frame with the streaming cloud shown, against it hidden.
			const frame = async (visible) => {
				await opened.evaluate((v) => {
					for (const cloud of window.viewer.result.pointClouds) cloud.visible = v;
				}, visible);
				return new Pixels(await opened.evaluate(renderAndReadCanvas));
			};
			const hidden = await frame(false);
			const shownFrame = await frame(true);
			let differing = 0;
			for (let i = 0; i < hidden.data.length; i += 4)
				if (hidden.data.subarray(i, i + 3).some((v, k) => v !== shownFrame.data[i + k]))
					differing++;
			expect(differing).toBeGreaterThan(0.05 * WIDTH * HEIGHT);
			expect(errors).toEqual([]);
		} finally {
			await opened.close();
		}
	});

	it('shows an error and keeps the last scene when a file is not X3D', async () => {
		const shown = await page.evaluate(async () => {
			const before = window.viewer.result;
			await window.viewer.openFiles([
				{ file: new File(['hello'], 'notes.x3d'), path: 'notes.x3d' },
			]);
			const box = document.getElementById('error');
			return {
				hidden: box.hidden,
				message: box.textContent,
				kept: window.viewer.result === before,
			};
		});
		expect(shown.hidden).toBe(false);
		expect(shown.message).toMatch(/^notes\.x3d:1:1: .*XML/);
		expect(shown.kept).toBe(true);
		expect(pageErrors).toEqual([]);
	});
});

/**
 * The pixel rectangle around the cloud's bounding box as the default scene's first
 * Viewpoint sees it, in float64 from the scene file's numbers: the cloud's
 * Transforms (translation inside rotation), the Viewpoint's position, orientation
 * and fieldOfView (X3D: the smaller side of the viewport spans it).
 */
function projectedCloudRectangle(scene, width, height) {
	const numbers = (tag, attribute) =>
		tag
			.match(new RegExp(`\\b${attribute}="([^"]+)"`))[1]
			.trim()
			.split(/\s+/)
			.map(Number);
	const viewpoint = scene.match(/<Viewpoint\b[^>]*>/)[0];
	const cloud = scene.match(/<Transform DEF="Cloud"[^>]*>\s*<Transform[^>]*>/)[0];
	const cloudRotation = numbers(cloud, 'rotation');
	const cloudTranslation = numbers(cloud.slice(cloud.indexOf('>') + 1), 'translation');
	const eye = numbers(viewpoint, 'position');
	const [ax, ay, az, angle] = numbers(viewpoint, 'orientation');
	const fieldOfView = numbers(viewpoint, 'fieldOfView')[0];
	const aspect = width / height;
	const tanY = Math.tan(fieldOfView / 2) * (aspect >= 1 ? 1 : 1 / aspect);
	const rect = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
	for (let corner = 0; corner < 8; corner++) {
		const local = [0, 1, 2].map((i) => ((corner >> i) & 1 ? CLOUD_MAX[i] : CLOUD_MIN[i]));
		const world = rotate(
			cloudRotation,
			local.map((v, i) => v + cloudTranslation[i]),
		);
		// Into the camera's frame: undo its position, then its orientation.
		const [x, y, z] = rotate(
			[ax, ay, az, -angle],
			world.map((v, i) => v - eye[i]),
		);
		const px = ((x / -z / (tanY * aspect) + 1) / 2) * width;
		const py = ((1 - y / -z / tanY) / 2) * height;
		rect.minX = Math.min(rect.minX, px);
		rect.maxX = Math.max(rect.maxX, px);
		rect.minY = Math.min(rect.minY, py);
		rect.maxY = Math.max(rect.maxY, py);
	}
	return rect;
}

/** Rodrigues' rotation of vector v by an X3D SFRotation (axis, angle). */
function rotate([ax, ay, az, angle], [x, y, z]) {
	const length = Math.hypot(ax, ay, az);
	const [kx, ky, kz] = [ax / length, ay / length, az / length];
	const cos = Math.cos(angle);
	const sin = Math.sin(angle);
	const dot = kx * x + ky * y + kz * z;
	return [
		x * cos + (ky * z - kz * y) * sin + kx * dot * (1 - cos),
		y * cos + (kz * x - kx * z) * sin + ky * dot * (1 - cos),
		z * cos + (kx * y - ky * x) * sin + kz * dot * (1 - cos),
	];
}
