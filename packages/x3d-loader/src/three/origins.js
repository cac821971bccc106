// Where a scene may make the loader fetch from. A scene names URLs (Inline,
// textures, BinaryGeometry buffers) that the loader fetches on its behalf; in
// Node (servers, converters) that is a request forgery unless the URLs are
// held to a policy: only http:, https:, data: and blob: schemes, no credentials
// in the URL, and an origin the app allows — by default in Node the root
// scene's own origin; in browsers every http(s) origin, since CORS already
// guards what a page may read.

const SCHEMES = new Set(['http:', 'https:', 'data:', 'blob:']);
const SCHEME = /^[a-z][a-z0-9+.-]*:/i;

/**
 * The policy of a load: a function from a URL (as the scene names it, resolved
 * against the file that references it; the LoadingManager's URL modifier is the
 * app's own and is not second-guessed) to null when allowed, or the reason it is
 * refused. Redirects are checked as they happen (fetch.js).
 * @param {string[] | ((url: URL) => boolean) | undefined} allowedOrigins  the loader option
 * @param {string} rootURL  the scene's own URL (or base path), for the default in Node
 * @returns {(url: string) => string | null}
 */
export function originPolicy(allowedOrigins, rootURL) {
	const base = globalThis.location?.href;
	const inBrowser = typeof document !== 'undefined';
	let rootOrigin = null;
	try {
		const root = new URL(rootURL, base);
		if (root.protocol === 'http:' || root.protocol === 'https:') rootOrigin = root.origin;
	} catch {
		// no root URL: only data: and blob: URLs are allowed by default outside browsers
	}
	const allowed = new Set(
		Array.isArray(allowedOrigins) ? allowedOrigins.map((origin) => new URL(origin).origin) : [],
	);
	return (text) => {
		// A relative URL (only when the scene's own URL is relative: the loader resolves
		// the others against it) goes where the scene came from.
		if (!SCHEME.test(text) && !text.startsWith('//') && base === undefined) return null;
		let url;
		try {
			url = new URL(text, base);
		} catch {
			return `'${clip(text)}' is not a URL that can be fetched here`;
		}
		if (!SCHEMES.has(url.protocol))
			return `the scheme ${url.protocol} is not fetched (only http:, https:, data: and blob:)`;
		if (url.username || url.password) return 'URLs with credentials are not fetched';
		if (url.protocol === 'data:' || url.protocol === 'blob:') return null;
		if (typeof allowedOrigins === 'function')
			return allowedOrigins(url) ? null : `${url.origin} is not allowed by allowedOrigins`;
		if (Array.isArray(allowedOrigins))
			return allowed.has(url.origin) ? null : `${url.origin} is not in allowedOrigins`;
		if (inBrowser) return null;
		if (url.origin === rootOrigin) return null;
		return `${url.origin} is not the scene's origin${rootOrigin ? ` (${rootOrigin})` : ''}; list it in allowedOrigins`;
	};
}

const clip = (text) => (text.length > 80 ? `${text.slice(0, 80)}…` : text);
