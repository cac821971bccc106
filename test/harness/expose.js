// The page half of the harness protocol, without three.js (pages of other engines
// import it too): a page script calls expose({ name: fn, ... }); the Node side waits
// for window.harnessReady and runs them with harness.call(name, ...args). Uncaught
// errors land in window.harnessError, which the Node side reports.

/** Publishes the page's functions to the test and marks the page ready. */
export function expose(functions) {
	window.harness = functions;
	window.harnessReady = true;
}

window.addEventListener('error', (event) => {
	// Chromium reports a ResizeObserver whose callback resizes what it observes
	// (X_ITE's canvas does) as an error event; it is a notice, not a failure.
	if (!event.error && /^ResizeObserver loop/.test(event.message)) return;
	window.harnessError = String(event.error?.stack ?? event.message);
});
window.addEventListener('unhandledrejection', (event) => {
	window.harnessError = String(event.reason?.stack ?? event.reason);
});

/** Bytes as base64, the form images take back to Node (page.evaluate returns JSON). */
export function toBase64(bytes) {
	let binary = '';
	const chunk = 0x8000;
	for (let i = 0; i < bytes.length; i += chunk) {
		binary += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
	}
	return btoa(binary);
}
