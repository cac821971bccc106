// Where scenes come from: a URL (samples, ?url=) or files the user picked or
// dropped. Dropped files are parsed from their bytes; their companions
// (textures, .bin buffers, Inlines) are found by a LoadingManager URL modifier
// that maps the names the scene uses to object URLs of the dropped files.
import { LoadingManager } from 'three';
import { X3DLoader } from '@pointprops/x3d-loader';

/** The base URL dropped files seem to live at; only the URL modifier ever sees it. */
const DROPPED_BASE = 'http://dropped.invalid/';

const SCENE_FILE = /\.(x3d|x3dz|x3d\.gz|html?|xhtml)$/i;

/**
 * A loaded scene and what to release when it is replaced.
 * @typedef {{ result: import('@pointprops/x3d-loader').X3DResult, name: string, dispose: () => void }} LoadedScene
 */

/** @returns {Promise<LoadedScene>} */
/** Streaming point clouds start with sizes that follow density (the budget slider then never opens holes). */
const LOADER_OPTIONS = { densitySize: true };

export async function loadURL(url) {
	const result = await new X3DLoader().setOptions(LOADER_OPTIONS).loadAsync(url);
	return { result, name: url, dispose() {} };
}

/**
 * Loads the scene among `files` (the shallowest X3D or HTML file), its references
 * resolved among the other files by relative path, else by file name.
 * @param {{ file: File, path: string }[]} files  path: relative to the dropped folder, or the file name
 * @returns {Promise<LoadedScene>}
 */
export async function loadFiles(files) {
	const main = mainSceneFile(files);
	if (!main) {
		const names = files.map(({ path }) => path).join(', ') || 'nothing';
		throw new Error(`No X3D file (.x3d, .x3dz, .html, .xhtml) among the dropped files: ${names}`);
	}
	const objectURLs = new Map(); // path → object URL, made on first use
	const byPath = new Map(files.map((entry) => [entry.path, entry.file]));
	const byName = new Map(files.map((entry) => [baseName(entry.path), entry.file]));
	const objectURL = (path) => {
		if (!objectURLs.has(path)) {
			const file = byPath.get(path) ?? byName.get(baseName(path));
			objectURLs.set(path, file ? URL.createObjectURL(file) : null);
		}
		return objectURLs.get(path);
	};
	const manager = new LoadingManager();
	manager.setURLModifier((url) => {
		if (!url.startsWith(DROPPED_BASE)) return url;
		// new URL() folds './' and '../'; the fragment (BinaryGeometry's #offset+stride) names no file.
		const path = decodeURIComponent(new URL(url).pathname.slice(1));
		return objectURL(path) ?? url;
	});
	const dispose = () => {
		for (const url of objectURLs.values()) if (url) URL.revokeObjectURL(url);
	};
	try {
		const loader = new X3DLoader(manager).setOptions(LOADER_OPTIONS);
		const result = await loader.parse(
			await main.file.arrayBuffer(),
			DROPPED_BASE + directoryOf(main.path),
			main.path,
		);
		return { result, name: main.path, dispose };
	} catch (error) {
		dispose();
		throw error;
	}
}

/** A URL as the warnings panel names it: dropped files by their path, the viewer's own files relative to the page. */
export function displayURL(url) {
	if (url.startsWith(DROPPED_BASE)) return url.slice(DROPPED_BASE.length);
	const page = new URL('.', location.href).href;
	return url.startsWith(page) ? url.slice(page.length) : url;
}

/** The files of a drop, folders walked, each with its path inside what was dropped. */
export async function droppedFiles(dataTransfer) {
	const entries = [...dataTransfer.items]
		.filter((item) => item.kind === 'file')
		.map((item) => item.webkitGetAsEntry?.());
	if (entries.length === 0 || entries.some((entry) => !entry)) {
		return [...dataTransfer.files].map((file) => ({ file, path: file.name }));
	}
	const files = [];
	for (const entry of entries) await walk(entry, '', files);
	return files;
}

/** The files of an <input type="file" multiple>, as droppedFiles gives them. */
export function pickedFiles(fileList) {
	return [...fileList].map((file) => ({ file, path: file.webkitRelativePath || file.name }));
}

async function walk(entry, prefix, files) {
	const path = prefix + entry.name;
	if (entry.isFile) {
		files.push({ file: await new Promise((done, fail) => entry.file(done, fail)), path });
		return;
	}
	const reader = entry.createReader();
	// readEntries returns a batch at a time (100 in Chromium) until an empty one.
	for (;;) {
		const batch = await new Promise((done, fail) => reader.readEntries(done, fail));
		if (batch.length === 0) break;
		for (const child of batch) await walk(child, path + '/', files);
	}
}

function mainSceneFile(files) {
	const depth = ({ path }) => path.split('/').length;
	return files
		.filter(({ path }) => SCENE_FILE.test(path))
		.sort((a, b) => depth(a) - depth(b) || a.path.localeCompare(b.path))[0];
}

function baseName(path) {
	return path.slice(path.lastIndexOf('/') + 1);
}

function directoryOf(path) {
	return path.slice(0, path.lastIndexOf('/') + 1);
}
