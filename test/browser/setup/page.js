// Helpers for browser tests: connect to the shared Chromium and open a page that records
// every page error and console error, so a test can assert there were none.
import puppeteer from 'puppeteer';
import { inject } from 'vitest';

let browserPromise;

export function baseURL() {
  return inject('baseURL');
}

export function browser() {
  browserPromise ??= puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), protocolTimeout: 120_000 });
  return browserPromise;
}

// Chrome's own performance notes about ReadPixels are not errors of ours.
const IGNORED = [/GPU stall due to ReadPixels/, /GL Driver Message/];

/**
 * Opens `path` (relative to the server root) in a new page of the given size.
 * @returns {Promise<{page: import('puppeteer').Page, problems: string[], close: () => Promise<void>}>}
 */
export async function openPage(path, { width = 640, height = 480, waitFor = null, deviceScaleFactor = 1 } = {}) {
  const b = await browser();
  // A fresh browser context per page: its own localStorage (the remembered language) and
  // cookies, so no test depends on what an earlier test left behind.
  const context = await b.createBrowserContext();
  const page = await context.newPage();
  await page.setViewport({ width, height, deviceScaleFactor });
  const problems = [];
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    const type = msg.type();
    if (type !== 'error' && type !== 'warn' && type !== 'warning') return;
    const text = msg.text();
    if (IGNORED.some((re) => re.test(text))) return;
    problems.push(`console.${type}: ${text}`);
  });
  page.on('requestfailed', (req) => {
    const failure = req.failure();
    if (failure && failure.errorText === 'net::ERR_ABORTED') return;
    problems.push(`requestfailed: ${req.url()} ${failure && failure.errorText}`);
  });
  await page.goto(baseURL() + path, { waitUntil: 'load' });
  if (waitFor) await page.waitForFunction(waitFor, { timeout: 30_000 });
  return { page, problems, close: () => context.close() };
}
