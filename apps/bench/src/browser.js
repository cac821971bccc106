// Opening one of the bench's pages in a launched Chromium: page errors, console
// warnings and failed requests are collected in page.errors (the report lists
// them), and the page must set window.harnessReady (test/harness/expose.js).

const log = (message) => process.stderr.write(`${message}\n`);

/**
 * @param {import('puppeteer').Browser} browser
 * @param {string} url
 * @param {{ width: number, height: number }} options  the viewport in CSS px
 */
export async function openPage(browser, url, options) {
	const page = await browser.newPage();
	page.errors = [];
	page.on('pageerror', (error) => page.errors.push(String(error?.stack ?? error)));
	page.on('console', (message) => {
		if (process.env.BENCH_DEBUG) log(`page: ${message.text()}`);
		if (message.type() === 'error' || message.type() === 'warn') page.errors.push(message.text());
	});
	page.on('response', (response) => {
		if (response.status() >= 400) page.errors.push(`HTTP ${response.status()} ${response.url()}`);
	});
	page.setDefaultTimeout(600_000);
	await page.setViewport({ width: options.width, height: options.height });
	await page.goto(url, { waitUntil: 'load' });
	await page
		.waitForFunction(() => window.harnessReady === true || window.harnessError, {
			timeout: 120_000,
		})
		.catch(() => {
			throw new Error(
				`bench: the page did not start in 120 s: ${page.errors.join('; ') || 'no message'}`,
			);
		});
	const startupError = await page.evaluate(() => window.harnessError);
	if (startupError) throw new Error(`bench: the page failed: ${startupError}`);
	return page;
}
