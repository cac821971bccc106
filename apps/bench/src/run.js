// Bench stub: replaced by the thesis's animation sweep.
import { launchBrowser } from '@pointprops/test/harness';

const { browser, executablePath, close } = await launchBrowser({ uncapped: true });
console.log(`bench: Chromium at ${executablePath}, ${await browser.version()}`);
await close();
