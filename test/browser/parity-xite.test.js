// Parity with X_ITE (a mature X3D browser, a devDependency of the loader): each
// conformance scene is drawn by X_ITE and by this loader at 128×128 from the same
// (first) Viewpoint with the headlight, at the loader's default colour model, and
// the two images must agree:
// - coverage IoU ≥ 0.98: pixels drawn by both / by either, where a renderer draws a
//   pixel when it differs (> 1/255 in a channel) from its render with every Shape
//   hidden (the background alone);
// - mean colour difference ≤ 8/255: the mean over pixels drawn by both of the mean
//   absolute RGB difference of the images as drawn (Background included).
// Text: X_ITE is given its Text component up front (it reads only the nodes of a
// file's profile and components, and the corpus's Text scenes are Interchange), and
// both draw SERIF in Droid Serif; this project's own Text scenes
// (test/fixtures/text/parity-*.x3d) are compared at 256×256, where strokes are
// several pixels wide, against the same thresholds.
// X_ITE's options: StraightenHorizon off (it would remove the authored roll of a
// Viewpoint), no antialiasing or multisampling (this loader draws without), PHONG
// shading (per-fragment lighting, as three.js; X_ITE's default is GOURAUD) and
// HIGH primitive quality (its MEDIUM spheres are visibly coarser than three's).
// EXCLUDED lists the scenes left out, KNOWN_DIFFERENCES those compared but not
// asserted (open work), each with its reason; scenes that draw nothing here
// (support/conformance.js drawsNothing) are left out too.
import { mkdtemp, rm, symlink, copyFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, Pixels } from '@pointprops/test/harness';
import { conformanceRoot, conformanceScenes, drawsNothing } from '../support/conformance.js';

const SIZE = 128;
/** Text parity scenes of this project (test/fixtures/text), drawn larger: glyph strokes several pixels wide. */
const TEXT_SCENES = ['parity-begin.x3d', 'parity-middle.x3d'];
const TEXT_SIZE = 256;
const textFixtures = fileURLToPath(new URL('../fixtures/text/', import.meta.url));
const MIN_IOU = 0.98;
const MAX_MEAN_DIFFERENCE = 8;

const cases = 'x3dom__x3dom/test/regression-suite/test/cases/';

/** Scenes left out of the comparison, and why. */
const EXCLUDED = {
	[`${cases}inlineEvents/inlineTest.x3d`]:
		"X3DOM's lower-case element names and CSS colour names in an .x3d file: X_ITE's XML parser reads neither and draws nothing",
	[`${cases}pixelTexture/pixelTexture.html`]:
		"X3DOM's filter name NEAREST (X3D's is NEAREST_PIXEL): the loader reads it, X_ITE filters linearly",
	[`${cases}routes/routes.html`]:
		'animated: X_ITE runs its TimeSensors from load; the loader gives the scene at rest and clips for the app to play',
	[`${cases}interpolators/interpolators.html`]:
		'animated: X_ITE runs its TimeSensors from load; the loader gives the scene at rest and clips for the app to play',
	[`${cases}lines/inline.html`]:
		'X_ITE does not load the Inline of an X3DOM page imported from the DOM in this harness (draws nothing); Inline URLs are tested in loader-urls.test.js',
};

/** Scenes compared and printed, but known to differ: open work, not asserted. */
const KNOWN_DIFFERENCES = {
	'michaliskambi__x3d-tests/pbr/enhanced_phong_material/occlusion_lizardman_normals_strength1.x3d':
		'X_ITE draws dark geometry above the legs that the loader does not draw (its normal and occlusion textures are missing from the corpus); not yet understood',
	'michaliskambi__x3d-tests/pbr/physical_material/occlusion_lizardman_normals_strength1.x3d':
		"PhysicalMaterial: three.js's MeshStandardMaterial under three's lights is not X_ITE's glTF PBR (and as above)",
	'michaliskambi__x3d-tests/newlines_in_string/newlines_in_string.x3d':
		"a newline inside a Text string (invalid X3D): X_ITE draws its font's blank .notdef glyph, the loader a '?' (as Castle Game Engine does) and warns",
	[`${cases}points/ArchimedesPointProperties.html`]:
		"PointProperties sprites: X_ITE's splats are smaller than the point material's; not yet understood",
};

let harness;
let xite;
let root;
beforeAll(async () => {
	root = await mkdtemp(join(tmpdir(), 'x3d-parity-'));
	const require = createRequire(new URL('../../packages/x3d-loader/package.json', import.meta.url));
	await symlink(conformanceRoot, join(root, 'conformance'));
	await symlink(textFixtures, join(root, 'text'));
	await symlink(dirname(require.resolve('x_ite')), join(root, 'x_ite'));
	await copyFile(
		fileURLToPath(new URL('./pages/xite.html', import.meta.url)),
		join(root, 'xite.html'),
	);
	harness = await openHarness({ entry: new URL('./pages/parity.page.js', import.meta.url), root });
	xite = await harness.browser.newPage();
	await xite.goto(`${harness.url}xite.html`, { waitUntil: 'load' });
	await xite.waitForFunction(() => window.xiteReady === true);
}, 120_000);
afterAll(async () => {
	await harness?.close();
	if (root) await rm(root, { recursive: true, force: true });
});

function compare(ours, theirs, size = SIZE) {
	const fa = new Pixels(ours.full);
	const fb = new Pixels(theirs.full);
	const a = new Pixels(ours.background);
	const b = new Pixels(theirs.background);
	const drawn = (full, background, x, y) => {
		const p = full.at(x, y);
		const q = background.at(x, y);
		return Math.max(Math.abs(p[0] - q[0]), Math.abs(p[1] - q[1]), Math.abs(p[2] - q[2])) > 1;
	};
	let both = 0;
	let either = 0;
	let difference = 0;
	for (let y = 0; y < size; y++) {
		for (let x = 0; x < size; x++) {
			const inA = drawn(fa, a, x, y);
			const inB = drawn(fb, b, x, y);
			if (inA || inB) either++;
			if (!(inA && inB)) continue;
			both++;
			const p = fa.at(x, y);
			const q = fb.at(x, y);
			difference += (Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) + Math.abs(p[2] - q[2])) / 3;
		}
	}
	return {
		iou: either ? both / either : 1,
		meanDifference: both ? difference / both : 0,
		drawn: either,
	};
}

/** PARITY_DUMP=dir writes each scene's four images as PNGs (for looking at a failure). */
async function dump(scene, images) {
	const { writeFile, mkdir } = await import('node:fs/promises');
	const { encodePNG } = await import('../support/png.js');
	await mkdir(process.env.PARITY_DUMP, { recursive: true });
	for (const [who, { full, background }] of Object.entries(images)) {
		for (const [kind, image] of Object.entries({ full, background })) {
			const pixels = new Pixels(image);
			const png = encodePNG(pixels.width, pixels.height, (x, y) => pixels.at(x, y));
			await writeFile(
				join(process.env.PARITY_DUMP, `${scene.replace(/\//g, '_')}.${who}.${kind}.png`),
				png,
			);
		}
	}
}

const rows = [];
afterAll(() => {
	if (rows.length) console.log(`X_ITE parity (${SIZE}×${SIZE}):\n${rows.join('\n')}`);
	console.log(
		`Excluded:\n${Object.entries(EXCLUDED)
			.map(([scene, why]) => `${scene}: ${why}`)
			.join('\n')}`,
	);
});

describe('parity with X_ITE on the conformance scenes', () => {
	for (const scene of conformanceScenes.filter((s) => !drawsNothing[s] && !EXCLUDED[s])) {
		const name = scene.replace(/^[^/]+\/(test\/(regression-suite\/test\/cases\/)?)?/, '');
		it(
			KNOWN_DIFFERENCES[scene] ? `${name} (known difference, not asserted)` : name,
			async () => {
				const url = `${harness.url}conformance/${scene}`;
				// PARITY_COLOR_MODEL=linear measures three.js's workflow instead (for comparison; it fails).
				const ours = await harness.call('render', url, SIZE, {
					colorModel: process.env.PARITY_COLOR_MODEL ?? 'x3d',
				});
				const theirs = await xite.evaluate((u, s) => window.xite.render(u, s), url, SIZE);
				const { iou, meanDifference, drawn } = compare(ours, theirs);
				if (process.env.PARITY_DUMP) dump(scene, { ours, theirs });
				const known = KNOWN_DIFFERENCES[scene];
				rows.push(
					`${scene}\tIoU ${iou.toFixed(4)}\tmean ΔRGB ${meanDifference.toFixed(2)}/255\t${drawn} px${known ? '\t(known difference, not asserted)' : ''}`,
				);
				if (known) return;
				expect(drawn).toBeGreaterThan(0);
				expect(iou).toBeGreaterThanOrEqual(MIN_IOU);
				expect(meanDifference).toBeLessThanOrEqual(MAX_MEAN_DIFFERENCE);
			},
			60_000,
		);
	}
});

describe('parity with X_ITE on Text (Droid Serif in both)', () => {
	for (const scene of TEXT_SCENES) {
		it(
			scene,
			async () => {
				const url = `${harness.url}text/${scene}`;
				const ours = await harness.call('render', url, TEXT_SIZE, {});
				const theirs = await xite.evaluate((u, s) => window.xite.render(u, s), url, TEXT_SIZE);
				const { iou, meanDifference, drawn } = compare(ours, theirs, TEXT_SIZE);
				if (process.env.PARITY_DUMP) dump(`text/${scene}`, { ours, theirs });
				rows.push(
					`text/${scene} (${TEXT_SIZE}×${TEXT_SIZE})\tIoU ${iou.toFixed(4)}\tmean ΔRGB ${meanDifference.toFixed(2)}/255\t${drawn} px`,
				);
				expect(drawn).toBeGreaterThan(0);
				expect(iou).toBeGreaterThanOrEqual(MIN_IOU);
				expect(meanDifference).toBeLessThanOrEqual(MAX_MEAN_DIFFERENCE);
			},
			60_000,
		);
	}
});
