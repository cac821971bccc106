// The viewer: opens X3D files (picker, drag and drop, ?url=, bundled samples)
// and shows them with controls for every PointProperties and lighting parameter.
// window.viewer exposes the view for scripts and tests; window.viewerReady turns
// true once the first scene has loaded (or failed to, then window.viewerError says why).
import { ViewerGUI } from './gui.js';
import { droppedFiles, loadFiles, loadURL, pickedFiles } from './loading.js';
import { StatusPanels } from './panels.js';
import { DEFAULT_SAMPLE, SAMPLES } from './samples.js';
import { SceneView } from './scene-view.js';
import { streamingStatus } from './streaming-controls.js';

const panels = new StatusPanels();
// Anything that goes wrong outside a load (no WebGL, a control's setter) shows too.
addEventListener('error', (event) => panels.showError('', event.error ?? event.message));
addEventListener('unhandledrejection', (event) => panels.showError('', event.reason));

const view = new SceneView(document.getElementById('view'));
// The status line follows the streaming clouds, a few times a second.
let lastStatus = 0;
view.onRender = () => {
	const now = performance.now();
	if (now - lastStatus < 250 || !view.result?.pointClouds?.length) return;
	lastStatus = now;
	panels.showStreaming(streamingStatus(view.result.pointClouds));
};
const picker = document.getElementById('file-picker');
const gui = new ViewerGUI(view, {
	samples: SAMPLES,
	onSample: (url) => openURL(url).catch(() => {}), // shown in the error box
	onOpen: () => picker.click(),
});

let shown = null; // the LoadedScene on screen
let latest = 0; // a newer load wins over one still under way

/** Loads with `load()` and shows the scene; errors are shown, the previous scene stays. */
async function open(load, name, sampleURL) {
	const ticket = ++latest;
	panels.loading(name);
	try {
		const loaded = await load();
		if (ticket !== latest) return loaded.dispose();
		shown?.dispose();
		shown = loaded;
		view.show(loaded.result);
		gui.showScene(sampleURL);
		panels.showResult(loaded);
	} catch (error) {
		if (ticket !== latest) return;
		console.error(error);
		panels.showError(name, error);
		throw error;
	}
}

/** Opens a scene by URL; `remember` puts it in the address (?url=) so a reload shows it again. */
function openURL(url, { remember = true } = {}) {
	if (remember) {
		const query = new URL(location.href);
		query.searchParams.set('url', url);
		history.replaceState(null, '', query);
	}
	const sample = SAMPLES.find((candidate) => candidate.url === url);
	return open(() => loadURL(url), url, sample?.url);
}

function openFiles(files) {
	const query = new URL(location.href);
	query.searchParams.delete('url');
	history.replaceState(null, '', query);
	const name = files.length === 1 ? files[0].path : `${files.length} files`;
	return open(() => loadFiles(files), name).catch(() => {});
}

picker.addEventListener('change', () => {
	if (picker.files.length) openFiles(pickedFiles(picker.files));
	picker.value = '';
});

// Drag and drop anywhere on the page: files, or a folder with a scene and its companions.
const dropZone = document.getElementById('drop-zone');
addEventListener('dragover', (event) => {
	event.preventDefault();
	dropZone.hidden = false;
});
addEventListener('dragleave', (event) => {
	if (!event.relatedTarget) dropZone.hidden = true;
});
addEventListener('drop', async (event) => {
	event.preventDefault();
	dropZone.hidden = true;
	openFiles(await droppedFiles(event.dataTransfer));
});

window.viewer = {
	view,
	gui,
	openURL,
	openFiles,
	get result() {
		return view.result;
	},
};

openURL(new URLSearchParams(location.search).get('url') || DEFAULT_SAMPLE, { remember: false })
	.catch((error) => (window.viewerError = String(error?.message ?? error)))
	.finally(() => (window.viewerReady = true));
