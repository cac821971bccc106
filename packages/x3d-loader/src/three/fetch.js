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

/**
 * A fetcher whose requests can all be aborted at once (a streaming cloud's,
 * disposed while nodes are in flight). Every request still goes through the
 * LoadingManager (URL modifier, itemStart/itemEnd).
 * @param {import('three').LoadingManager} manager
 * @param {{ requestHeader?: object, withCredentials?: boolean }} [options]
 */
export function createFetcher(manager, { requestHeader = {}, withCredentials = false } = {}) {
	if (typeof ProgressEvent !== 'undefined') {
		const loaders = {};
		const loaderFor = (responseType) => {
			if (!loaders[responseType]) {
				const loader = new FileLoader(manager);
				loader.setResponseType(responseType);
				loader.setRequestHeader(requestHeader);
				loader.setWithCredentials(withCredentials);
				loaders[responseType] = loader;
			}
			return loaders[responseType];
		};
		return {
			fetch: (url, responseType = 'arraybuffer') => loaderFor(responseType).loadAsync(url),
			abort: () => Object.values(loaders).forEach((loader) => loader.abort()),
		};
	}
	let controller = new AbortController();
	return {
		async fetch(url, responseType = 'arraybuffer') {
			const resolved = manager.resolveURL(url);
			manager.itemStart(resolved);
			try {
				const response = await fetch(resolved, {
					headers: requestHeader,
					signal: controller.signal,
				});
				if (!response.ok)
					throw new Error(
						`fetch for "${response.url}" responded with ${response.status}: ${response.statusText}`,
					);
				return responseType === 'text' ? await response.text() : await response.arrayBuffer();
			} catch (error) {
				manager.itemError(resolved);
				throw error;
			} finally {
				manager.itemEnd(resolved);
			}
		},
		abort() {
			controller.abort();
			controller = new AbortController();
		},
	};
}
