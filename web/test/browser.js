// Debian's Chromium, headless, driven by playwright-core (which must not download a browser of its own). WebGL there
// is SwiftShader: software rendering. The flags keep Chromium off the network this machine does not have.
import { chromium } from 'playwright-core';

export const chromiumPath = process.env.CHROMIUM ?? '/usr/bin/chromium';

export function launchChromium() {
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [
      '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
      '--disable-quic', '--disable-features=Translate,MediaRouter,OptimizationHints',
    ],
  });
}

/** A page that records what it logs as errors (console.error, uncaught exceptions, failed requests). */
export async function openPage(browser, url, viewport = { width: 960, height: 640 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => errors.push(`page: ${error.message}`));
  page.on('requestfailed', async (request) => {
    // A body the page stopped reading after it had what it needed (three.js's FileLoader streams .gltf text) is
    // reported as aborted although it was answered: not an error.
    const failure = request.failure()?.errorText;
    const response = await request.response().catch(() => null);
    if (failure === 'net::ERR_ABORTED' && response?.ok()) return;
    errors.push(`request: ${request.url()} ${failure}`);
  });
  await page.goto(url);
  return { page, errors };
}
