import { describe, expect, it } from 'vitest';
import { BrowserNotFoundError, findBrowser } from '@pointprops/test/harness/find-browser';

const none = async () => undefined;

describe('findBrowser', () => {
	it('prefers PUPPETEER_EXECUTABLE_PATH, then CHROME_PATH', async () => {
		const env = { PUPPETEER_EXECUTABLE_PATH: process.execPath, CHROME_PATH: '/nope' };
		expect(await findBrowser({ env, systemPaths: [], puppeteerCache: none })).toEqual({
			path: process.execPath,
			source: 'env PUPPETEER_EXECUTABLE_PATH',
		});
		const chromeOnly = { CHROME_PATH: process.execPath };
		expect(
			(await findBrowser({ env: chromeOnly, systemPaths: [], puppeteerCache: none })).source,
		).toBe('env CHROME_PATH');
	});

	it('rejects an env var that points at nothing, with the install hint', async () => {
		const env = { CHROME_PATH: '/no/such/chrome' };
		await expect(
			findBrowser({ env, systemPaths: [process.execPath], puppeteerCache: none }),
		).rejects.toThrow(/CHROME_PATH=\/no\/such\/chrome does not exist/);
	});

	it('falls back to system browsers, then puppeteer’s cache', async () => {
		const system = await findBrowser({
			env: {},
			systemPaths: ['/nope', process.execPath],
			puppeteerCache: none,
		});
		expect(system).toEqual({ path: process.execPath, source: 'system' });
		const cache = await findBrowser({
			env: {},
			systemPaths: ['/nope'],
			puppeteerCache: async () => process.execPath,
		});
		expect(cache.source).toBe('puppeteer cache');
	});

	it('fails with a message that says how to install a browser', async () => {
		const attempt = findBrowser({ env: {}, systemPaths: ['/nope'], puppeteerCache: none });
		await expect(attempt).rejects.toBeInstanceOf(BrowserNotFoundError);
		await expect(attempt).rejects.toThrow(/apt-get install -y chromium/);
		await expect(attempt).rejects.toThrow(/PUPPETEER_EXECUTABLE_PATH/);
	});
});
