// Every URL of a scene is resolved once, against the file that references it, for
// scenes loaded by an absolute, a relative and a root-relative URL (and through
// setPath): Inlines (nested, `..`, `/root`, `./x/../`), BinaryGeometry buffers and ImageTexture images.
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LoadingManager, Texture } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';
import { startServer } from '@pointprops/test/harness';

const fixtures = fileURLToPath(new URL('../fixtures/urls/', import.meta.url));
let server;
beforeAll(async () => {
	server = await startServer({ root: fixtures });
});
afterAll(() => server?.close());

/**
 * Records every URL the loader asks for, as it asks (before the modifier), and
 * serves relative and root-relative ones from the test server (Node's fetch
 * needs absolute URLs; a page would resolve them against its location).
 */
function servingManager() {
	const manager = new LoadingManager();
	manager.requested = [];
	manager.setURLModifier((url) => {
		manager.requested.push(url);
		if (/^https?:/.test(url)) return url;
		return server.url + url.replace(/^\//, '');
	});
	return manager;
}

/** What scene.x3d (in site/scenes/sub/) must fetch, each exactly once, with `prefix` for its folder's site. */
const expectedRequests = (site) =>
	[
		`${site}site/scenes/sub/scene.x3d`,
		`${site}site/scenes/sub/child.x3d`,
		`${site}site/scenes/sub/grand/leaf.x3d`,
		`${site}site/scenes/up.x3d`,
		`${site}site/root.x3d`,
		`${site}site/scenes/sub/data.bin`,
	].sort();

const pointXs = (scene) => {
	const xs = [];
	scene.traverse((object) => {
		if (!object.isPoints) return;
		const position = object.geometry.getAttribute('position');
		for (let i = 0; i < position.count; i++) xs.push(position.getX(i) + position.getY(i) * 10);
	});
	return xs.sort((a, b) => a - b);
};

// child (0) and its leaf (1) twice (child.x3d and ./grand/../child.x3d are one URL), up (2), root (3), data.bin (10, 20).
const EXPECTED_POINTS = [0, 0, 1, 1, 2, 3, 10, 20];

/** Loads `url`; images go to a texture loader that only records their URLs. */
async function loadScene(url, configure = (loader) => loader) {
	const manager = servingManager();
	const images = [];
	const textureLoader = { loadAsync: async (image) => (images.push(image), new Texture()) };
	const loader = configure(new X3DLoader(manager).setTextureLoader(textureLoader));
	const result = await loader.loadAsync(url);
	return { manager, result, images };
}

describe('scene URLs resolved once', () => {
	it('absolute scene URL', async () => {
		const { manager, result, images } = await loadScene(`${server.url}site/scenes/sub/scene.x3d`);
		expect(manager.requested.sort()).toEqual(expectedRequests(server.url));
		expect(images).toEqual([`${server.url}site/scenes/textures/a.png`]);
		expect(result.warnings.map(String)).toEqual([]);
		expect(pointXs(result.scene)).toEqual(EXPECTED_POINTS);
	});

	it('relative scene URL (the README example)', async () => {
		const { manager, result, images } = await loadScene('site/scenes/sub/scene.x3d');
		expect(images).toEqual(['site/scenes/textures/a.png']);
		const requested = manager.requested.map((url) => url.replace(/^\/site\/root/, 'site/root'));
		// The root-relative Inline stays root-relative: '/site/root.x3d', never 'site/scenes/sub//site/…'.
		expect(manager.requested).toContain('/site/root.x3d');
		expect(requested.sort()).toEqual(expectedRequests(''));
		expect(result.warnings.map(String)).toEqual([]);
		expect(pointXs(result.scene)).toEqual(EXPECTED_POINTS);
	});

	it('root-relative scene URL', async () => {
		const { manager, result, images } = await loadScene('/site/scenes/sub/scene.x3d');
		expect(images).toEqual(['/site/scenes/textures/a.png']);
		expect(manager.requested.sort()).toEqual(expectedRequests('/'));
		expect(result.warnings.map(String)).toEqual([]);
		expect(pointXs(result.scene)).toEqual(EXPECTED_POINTS);
	});

	it('relative scene URL under setPath, absolute and relative', async () => {
		const absolute = await loadScene('sub/scene.x3d', (l) =>
			l.setPath(`${server.url}site/scenes/`),
		);
		expect(absolute.manager.requested.sort()).toEqual(expectedRequests(server.url));
		const relative = await loadScene('sub/scene.x3d', (l) => l.setPath('site/scenes/'));
		expect(
			relative.manager.requested.map((u) => u.replace(/^\/site\/root/, 'site/root')).sort(),
		).toEqual(expectedRequests(''));
		expect(pointXs(relative.result.scene)).toEqual(EXPECTED_POINTS);
	});

	it('setResourcePath is the base of the scene’s references', async () => {
		const manager = servingManager();
		const text = `<X3D><Scene><Inline url='"child.x3d"'/></Scene></X3D>`;
		const loader = new X3DLoader(manager).setResourcePath('site/scenes/sub/');
		const result = await loader.parse(text, loader.resourcePath, 'inline.x3d');
		expect(manager.requested.sort()).toEqual(
			['site/scenes/sub/child.x3d', 'site/scenes/sub/grand/leaf.x3d'].sort(),
		);
		expect(pointXs(result.scene)).toEqual([0, 1]);
	});
});
