// Finds a Chromium or Chrome for puppeteer, shared by the tests and the bench.
// Order: an environment variable, then a system browser, then puppeteer's own
// cache. No browser is never a silent skip: callers get an error that says how
// to install one.
import { existsSync } from 'node:fs';

const ENV_VARS = ['PUPPETEER_EXECUTABLE_PATH', 'CHROME_PATH'];

const SYSTEM_BROWSERS = [
	'/usr/bin/chromium',
	'/usr/bin/chromium-browser',
	'/usr/bin/google-chrome',
	'/usr/bin/google-chrome-stable',
	'/snap/bin/chromium',
	'/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
	'/Applications/Chromium.app/Contents/MacOS/Chromium',
	'C:\\Program Files\\Google\\Chrome\\Application\\chrome.exe',
];

export const INSTALL_HINT = [
	'No Chromium or Chrome was found for the browser tests.',
	'Install one and run again:',
	'  Debian/Ubuntu: sudo apt-get update && sudo apt-get install -y chromium',
	'  or point PUPPETEER_EXECUTABLE_PATH (or CHROME_PATH) at a Chrome/Chromium binary',
	'  or, where downloads work: pnpm --filter @pointprops/test exec puppeteer browsers install chrome',
].join('\n');

export class BrowserNotFoundError extends Error {
	constructor(detail = '') {
		super(detail ? `${INSTALL_HINT}\n${detail}` : INSTALL_HINT);
		this.name = 'BrowserNotFoundError';
	}
}

/**
 * @param {{ env?: Record<string, string | undefined>, systemPaths?: string[], puppeteerCache?: () => Promise<string | undefined> }} [options]
 *   overridable for tests of this function itself
 * @returns {Promise<{ path: string, source: string }>}
 */
export async function findBrowser(options = {}) {
	const env = options.env ?? process.env;
	for (const name of ENV_VARS) {
		const value = env[name];
		if (!value) continue;
		if (existsSync(value)) return { path: value, source: `env ${name}` };
		// An explicit choice that points nowhere is an error, not a fallback.
		throw new BrowserNotFoundError(`${name}=${value} does not exist.`);
	}
	for (const candidate of options.systemPaths ?? SYSTEM_BROWSERS) {
		if (existsSync(candidate)) return { path: candidate, source: 'system' };
	}
	const cached = await (options.puppeteerCache ?? puppeteerCachePath)();
	if (cached && existsSync(cached)) return { path: cached, source: 'puppeteer cache' };
	throw new BrowserNotFoundError();
}

async function puppeteerCachePath() {
	try {
		const { default: puppeteer } = await import('puppeteer');
		return puppeteer.executablePath();
	} catch {
		return undefined;
	}
}
