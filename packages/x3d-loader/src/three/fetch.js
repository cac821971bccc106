// Fetching one resource through the LoadingManager. In browsers this is
// three.js's FileLoader. three.js's FileLoader needs the DOM's ProgressEvent,
// which Node lacks, so there the same steps (URL modifier, itemStart/itemEnd,
// THREE.Cache) run around a plain fetch.
import { Cache, FileLoader } from 'three';

/**
 * @param {import('three').LoadingManager} manager
 * @param {string} url
 * @param {{ responseType?: 'arraybuffer' | 'text', requestHeader?: object, withCredentials?: boolean, path?: string, onProgress?: (event: object) => void }} [options]
 * @returns {Promise<ArrayBuffer | string>}
 */
export function fetchResource(manager, url, options = {}) {
	const {
		responseType = 'arraybuffer',
		requestHeader = {},
		withCredentials = false,
		path = '',
		onProgress,
	} = options;
	if (typeof ProgressEvent !== 'undefined') {
		const loader = new FileLoader(manager);
		loader.setPath(path);
		loader.setResponseType(responseType);
		loader.setRequestHeader(requestHeader);
		loader.setWithCredentials(withCredentials);
		return loader.loadAsync(url, onProgress);
	}
	return fetchWithoutDOM(manager, path + url, responseType, requestHeader, onProgress);
}

async function fetchWithoutDOM(manager, url, responseType, headers, onProgress) {
	const resolved = manager.resolveURL(url);
	const cached = Cache.get(`file:${resolved}`);
	if (cached !== undefined) return cached;
	manager.itemStart(resolved);
	try {
		const response = await fetch(resolved, { headers });
		if (!response.ok)
			throw new Error(
				`fetch for "${response.url}" responded with ${response.status}: ${response.statusText}`,
			);
		const data = responseType === 'text' ? await response.text() : await response.arrayBuffer();
		const size = typeof data === 'string' ? data.length : data.byteLength;
		onProgress?.({ type: 'progress', lengthComputable: true, loaded: size, total: size });
		Cache.add(`file:${resolved}`, data);
		return data;
	} catch (error) {
		manager.itemError(resolved);
		throw error;
	} finally {
		manager.itemEnd(resolved);
	}
}
