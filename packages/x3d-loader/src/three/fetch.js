// Fetching one resource through the LoadingManager. In browsers this is
// three.js's FileLoader. three.js's FileLoader needs the DOM's ProgressEvent,
// which Node lacks, so there the same steps (URL modifier, itemStart/itemEnd,
// THREE.Cache) run around a plain fetch. Both ends are bounded: a timeout, a
// size, and (given a policy) where the URL and, in Node, each redirect may go.
import { Cache, FileLoader } from 'three';

const MAX_REDIRECTS = 10;

/**
 * @param {import('three').LoadingManager} manager
 * @param {string} url
 * @param {{ responseType?: 'arraybuffer' | 'text', requestHeader?: object, withCredentials?: boolean, path?: string,
 *   onProgress?: (event: object) => void, timeout?: number, maxBytes?: number, policy?: (url: string) => string | null }} [options]
 * @returns {Promise<ArrayBuffer | string>}
 */
export async function fetchResource(manager, url, options = {}) {
	const {
		responseType = 'arraybuffer',
		requestHeader = {},
		withCredentials = false,
		path = '',
		onProgress,
		timeout = Infinity,
		maxBytes = Infinity,
		policy,
	} = options;
	const refused = policy?.(path + url);
	if (refused) throw new Error(`not fetched: ${refused}`);
	const target = manager.resolveURL(path + url);
	if (typeof ProgressEvent !== 'undefined') {
		const loader = new FileLoader(manager);
		loader.setPath(path);
		loader.setResponseType(responseType);
		loader.setRequestHeader(requestHeader);
		loader.setWithCredentials(withCredentials);
		const data = await withTimeout(loader.loadAsync(url, onProgress), timeout, () =>
			loader.abort(),
		);
		if (sizeOf(data) > maxBytes) throw tooLarge(target, maxBytes);
		return data;
	}
	return fetchWithoutDOM(manager, target, {
		responseType,
		headers: requestHeader,
		onProgress,
		timeout,
		maxBytes,
		policy,
	});
}

function withTimeout(promise, timeout, abort) {
	if (!(timeout < Infinity)) return promise;
	let timer;
	const expired = new Promise((_, reject) => {
		timer = setTimeout(() => {
			abort();
			reject(new Error(`no answer within ${timeout} ms (fetchTimeout)`));
		}, timeout);
	});
	return Promise.race([promise, expired]).finally(() => clearTimeout(timer));
}

const sizeOf = (data) => (typeof data === 'string' ? data.length : (data?.byteLength ?? 0));
const tooLarge = (url, maxBytes) =>
	new Error(`${url} is larger than ${maxBytes} bytes (maxFileBytes)`);

async function fetchWithoutDOM(
	manager,
	resolved,
	{ responseType, headers, onProgress, timeout, maxBytes, policy },
) {
	const cached = Cache.get(`file:${resolved}`);
	if (cached !== undefined) return cached;
	manager.itemStart(resolved);
	const controller = new AbortController();
	const timer =
		timeout < Infinity
			? setTimeout(
					() => controller.abort(new Error(`no answer within ${timeout} ms (fetchTimeout)`)),
					timeout,
				)
			: undefined;
	try {
		let response;
		let url = resolved;
		// Redirects are followed by hand, so that each hop is held to the policy too.
		for (let hop = 0; ; hop++) {
			response = await fetch(url, { headers, redirect: 'manual', signal: controller.signal });
			const location = response.headers.get('location');
			if (!(response.status >= 300 && response.status < 400 && location)) break;
			if (hop >= MAX_REDIRECTS)
				throw new Error(`more than ${MAX_REDIRECTS} redirects from ${resolved}`);
			const next = new URL(location, url);
			// A redirect within the origin is the server's own business; elsewhere, the policy's.
			const refused = next.origin === new URL(url).origin ? null : policy?.(next.href);
			if (refused) throw new Error(`redirected to ${next.href}, not fetched: ${refused}`);
			url = next.href;
		}
		if (!response.ok)
			throw new Error(
				`fetch for "${url}" responded with ${response.status}: ${response.statusText}`,
			);
		const declared = Number(response.headers.get('content-length'));
		if (declared > maxBytes) throw tooLarge(url, maxBytes);
		const bytes = await readBody(response, url, maxBytes);
		const data = responseType === 'text' ? new TextDecoder().decode(bytes) : bytes.buffer;
		const size = bytes.byteLength;
		onProgress?.({ type: 'progress', lengthComputable: true, loaded: size, total: size });
		Cache.add(`file:${resolved}`, data);
		return data;
	} catch (error) {
		manager.itemError(resolved);
		if (controller.signal.aborted && controller.signal.reason instanceof Error)
			throw controller.signal.reason;
		throw error;
	} finally {
		clearTimeout(timer);
		manager.itemEnd(resolved);
	}
}

/** The body, chunk by chunk, stopping at maxBytes. */
async function readBody(response, url, maxBytes) {
	if (!response.body) return new Uint8Array(await response.arrayBuffer());
	const reader = response.body.getReader();
	const chunks = [];
	let total = 0;
	for (;;) {
		const { done, value } = await reader.read();
		if (done) break;
		total += value.byteLength;
		if (total > maxBytes) {
			reader.cancel().catch(() => {});
			throw tooLarge(url, maxBytes);
		}
		chunks.push(value);
	}
	if (
		chunks.length === 1 &&
		chunks[0].byteOffset === 0 &&
		chunks[0].byteLength === chunks[0].buffer.byteLength
	)
		return chunks[0];
	const out = new Uint8Array(total);
	let offset = 0;
	for (const chunk of chunks) {
		out.set(chunk, offset);
		offset += chunk.byteLength;
	}
	return out;
}
/**
 * A fetcher whose requests can all be aborted at once (a streaming cloud's,
 * disposed while nodes are in flight). Every request still goes through the
 * LoadingManager (URL modifier, itemStart/itemEnd).
 * @param {import('three').LoadingManager} manager
 * @param {{ requestHeader?: object, withCredentials?: boolean, policy?: (url: string) => string | null }} [options]
 *   policy: the load's origin policy (origins.js), checked on every URL
 */
export function createFetcher(
	manager,
	{ requestHeader = {}, withCredentials = false, policy } = {},
) {
	const checked = (url) => {
		const refused = policy?.(url);
		if (refused) throw new Error(`not fetched: ${refused}`);
	};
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
			fetch: async (url, responseType = 'arraybuffer') => {
				checked(url);
				return loaderFor(responseType).loadAsync(url);
			},
			abort: () => Object.values(loaders).forEach((loader) => loader.abort()),
		};
	}
	let controller = new AbortController();
	return {
		async fetch(url, responseType = 'arraybuffer') {
			checked(url);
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
