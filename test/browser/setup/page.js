// Helpers for browser tests: connect to the shared browser (Chromium, or Firefox in the
// `firefox` project) and open a page that records every page error, console error or
// warning, failed request and Content-Security-Policy violation, so a test can assert there
// were none. Tests pass options to openPage instead of collecting these themselves.
import puppeteer from 'puppeteer';
import { afterAll, beforeAll, inject } from 'vitest';

let browserPromise;

export function baseURL() {
  return inject('baseURL');
}

/** 'chrome' or 'firefox': the browser the globalSetup of this project started. */
export function browserName() {
  return inject('browserName') ?? 'chrome';
}

/**
 * The browser context of this test file's pages in Chromium: one per file, so that a page
 * opened again finds the site's modules in the HTTP cache and their compiled code in V8's
 * cache (half the CPU of a page load in a new context), while each page still starts with
 * empty storage (openPage clears it). Firefox, over WebDriver BiDi, has no such clearing:
 * there each page gets a context of its own.
 * @returns {Promise<import('puppeteer').BrowserContext | null>}
 */
function fileContext() {
  if (browserName() === 'firefox') return Promise.resolve(null);
  contextPromise ??= browser().then((b) => b.createBrowserContext());
  return contextPromise;
}

let contextPromise;

/** Empties `origin`'s storage in the page's context (local storage, IndexedDB, cookies, ...), not its caches. */
async function clearStorage(page, origin) {
  const cdp = await page.createCDPSession();
  await cdp.send('Storage.clearDataForOrigin', {
    origin,
    storageTypes: 'cookies,local_storage,indexeddb,websql,service_workers,cache_storage,file_systems',
  });
  await cdp.detach();
}

export function browser() {
  browserPromise ??= (
    browserName() === 'firefox'
      ? puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), protocol: 'webDriverBiDi', protocolTimeout: 230_000 })
      : puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint'), protocolTimeout: 230_000 })
  );
  return browserPromise;
}

/** Closes this test file's connection to the shared browser (the browser keeps running). */
export async function disconnect() {
  if (!browserPromise) return;
  if (contextPromise) await (await contextPromise).close().catch(() => {});
  contextPromise = undefined;
  const b = await browserPromise;
  browserPromise = undefined;
  await b.disconnect();
}

// Not the page's problems: Chrome's notes on its own GPU work; Firefox's line for a font download that a navigation
// (reload, goto) cancelled: status 2152398850 is NS_BINDING_ABORTED, the same cancel that
// requestfailed skips below. A font that really fails to load has another status.
const IGNORED = [/GPU stall due to ReadPixels/, /GL Driver Message/, /downloadable font: download failed .*status=2152398850\b/];
// The dev server's own client opens a WebSocket (for hot reload, which the tests turn off);
// the built site has no such client, so what a policy says about that socket is not the page's.
const DEV_SOCKET = /WebSocket connection to 'ws:|Connecting to 'ws:/;

/** The server's answer to `url`, fetched from Node, with a Content-Security-Policy header added. */
async function withPolicy(url, policy) {
  const res = await fetch(url);
  const headers = Object.fromEntries(res.headers);
  // fetch has already decoded the body: its length and encoding are no longer the server's.
  delete headers['content-length'];
  delete headers['content-encoding'];
  return { status: res.status, headers: { ...headers, 'content-security-policy': policy }, body: await res.text() };
}

/**
 * Opens `path` (relative to the server root, or an absolute http URL) in a new page whose
 * origin starts with empty storage: no remembered language, no cookies, so no test depends
 * on what an earlier test left behind. In Chromium the pages of a test file share one browser
 * context (its caches; see fileContext), in Firefox each has its own.
 *
 * Every problem is a line in `problems`: `pageerror: ...`, `console.error: text (at url)`,
 * `console.warn: ...`, `requestfailed: url reason`, and with `httpErrors` `HTTP 404: url`.
 * A request answered by `intercept` may fail on purpose: the browser's "Failed to load
 * resource" line and the failed request for it are not problems.
 *
 * @param {string} path
 * @param {object} [o]
 * @param {number} [o.width]  viewport, CSS pixels
 * @param {number} [o.height]
 * @param {number} [o.deviceScaleFactor]
 * @param {(() => any) | string | null} [o.waitFor]  a page function to wait for after load
 * @param {number} [o.waitTimeout]  ms for the load and for waitFor
 * @param {'en' | 'zh' | null} [o.lang]  the remembered language, set before any page script runs
 * @param {RegExp[]} [o.ignore]  problem lines that are expected by this test (matched against the whole line)
 * @param {((url: string) => object | 'abort' | null) | null} [o.intercept]  answers a request
 *   (puppeteer's respond() argument, or 'abort' for a dropped connection) or lets it through (null)
 * @param {boolean} [o.httpErrors]  also count responses with status >= 400 as problems
 * @param {boolean} [o.bypassCSP]  ignore the page's Content-Security-Policy (only to inject test tools)
 * @param {string | null} [o.csp]  serve the document with this Content-Security-Policy header, as the
 *   built site is served (the dev server sends none); what the policy says about the dev server's
 *   own hot-reload WebSocket is not counted (the built site has no such socket)
 * @param {((page: import('puppeteer').Page) => Promise<void>) | null} [o.beforeLoad]  runs before the
 *   page is loaded (e.g. page.evaluateOnNewDocument to take WebGL away)
 * @returns {Promise<{page: import('puppeteer').Page, problems: string[], response: import('puppeteer').HTTPResponse | null,
 *   violations: () => Promise<string[]>, answered: Set<string>, close: () => Promise<void>}>}
 */
export async function openPage(
  path,
  {
    width = 640,
    height = 480,
    deviceScaleFactor = 1,
    waitFor = null,
    waitTimeout = 120_000,
    lang = null,
    ignore = [],
    intercept = null,
    httpErrors = false,
    bypassCSP = false,
    csp = null,
    beforeLoad = null,
  } = {},
) {
  const shared = await fileContext();
  const context = shared ?? (await (await browser()).createBrowserContext());
  const page = await context.newPage();
  // Puppeteer's 30 s defaults are short for a loaded 2-core machine; vitest's timeout is the bound.
  page.setDefaultTimeout(120_000);
  await page.setViewport({ width, height, deviceScaleFactor });
  if (bypassCSP) await page.setBypassCSP(true);
  await page.evaluateOnNewDocument(
    (lang, devSocket) => {
      window.__csp = [];
      document.addEventListener('securitypolicyviolation', (e) => {
        if (devSocket && e.blockedURI.startsWith('ws:')) return; // see DEV_SOCKET
        window.__csp.push(`${e.violatedDirective} blocked ${e.blockedURI} (${e.sourceFile}:${e.lineNumber})`);
      });
      if (lang) localStorage.setItem('gyrogl.lang', lang);
    },
    lang,
    csp !== null,
  );

  const problems = [];
  // The URLs this page's intercept answered, so a test can tell them from the rest.
  const answered = new Set();
  const skip = [...IGNORED, ...(csp ? [DEV_SOCKET] : []), ...ignore];
  const report = (line) => {
    if (!skip.some((re) => re.test(line))) problems.push(line);
  };
  page.on('pageerror', (err) => report(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    const type = msg.type();
    if (type !== 'error' && type !== 'warn' && type !== 'warning') return;
    const at = msg.location()?.url;
    // The browser's own line about a response this test's intercept made fail on purpose.
    if (/^Failed to load resource/.test(msg.text()) && answered.has(at ?? '')) return;
    report(`console.${type}: ${msg.text()}${at ? ` (at ${at})` : ''}`);
  });
  page.on('requestfailed', (req) => {
    const reason = req.failure()?.errorText ?? 'unknown';
    if (answered.has(req.url())) return; // dropped on purpose by intercept
    // A navigation or an image the page itself cancelled is not a failure.
    if (reason === 'net::ERR_ABORTED' || reason === 'NS_BINDING_ABORTED') return;
    report(`requestfailed: ${req.url()} ${reason}`);
  });
  if (httpErrors) {
    page.on('response', (res) => {
      if (res.status() >= 400) report(`HTTP ${res.status()}: ${res.url()}`);
    });
  }

  if (intercept || csp) {
    await page.setRequestInterception(true);
    page.on('request', async (req) => {
      const answer = intercept ? intercept(req.url()) : null;
      if (answer) {
        answered.add(req.url());
        if (answer === 'abort') req.abort('connectionreset');
        else req.respond(answer);
      } else if (csp && req.isNavigationRequest()) {
        req.respond(await withPolicy(req.url(), csp));
      } else req.continue();
    });
  }

  if (beforeLoad) await beforeLoad(page);
  const url = /^https?:/.test(path) ? path : baseURL() + path;
  if (shared) await clearStorage(page, new URL(url).origin);
  const response = await page.goto(url, { waitUntil: 'load', timeout: waitTimeout });
  if (waitFor) await page.waitForFunction(waitFor, { timeout: waitTimeout });
  return {
    page,
    problems,
    response,
    answered,
    violations: () => page.evaluate(() => window.__csp),
    close: () => (shared ? page.close() : context.close()),
  };
}

/**
 * {@link openPage} before the file's tests and its context closed after them (vitest's
 * beforeAll/afterAll): the handle returned is filled in when the page is open.
 * @param {Parameters<typeof openPage>} args
 * @returns {Awaited<ReturnType<typeof openPage>>}
 */
export function usePage(...args) {
  const h = /** @type {any} */ ({});
  beforeAll(async () => Object.assign(h, await openPage(...args)));
  afterAll(() => h.close?.());
  return h;
}

/**
 * {@link usePage} for an extras test (test/browser/extras-<part>.test.js): the page that runs
 * test/browser/pages/extras-<part>.js (extras.html?part=<part>; Orbit has a page of its own,
 * extras-orbit.html), ready once that script sets window.extrasReady.
 * @param {'helpers' | 'loaders' | 'polyline' | 'orbit'} part
 * @param {{ width: number, height: number }} viewport
 */
export function useExtrasPage(part, { width, height }) {
  const path = part === 'orbit' ? 'extras-orbit.html' : `extras.html?part=${part}`;
  return usePage(`/test/browser/pages/${path}`, { width, height, waitFor: () => window.extrasReady });
}

/**
 * Waits until the page has drawn `n` animation frames: "nothing moved" checks count frames
 * instead of sleeping, so a slow machine cannot make them pass or fail by accident.
 * @param {import('puppeteer').Page} page
 * @param {number} [n=10]
 */
export function frames(page, n = 10) {
  return page.evaluate(
    (count) =>
      new Promise((resolve) => {
        let seen = 0;
        const next = () => (++seen >= count ? resolve(undefined) : requestAnimationFrame(next));
        requestAnimationFrame(next);
      }),
    n,
  );
}

/** Waits for `fn` to become true in the page, with a limit only a hang can reach. */
export function until(page, fn, arg) {
  return page.waitForFunction(fn, { timeout: 180_000, polling: 'raf' }, arg);
}

/**
 * Clicks a text input and selects its whole value, as a triple click does (WebDriver BiDi,
 * which drives Firefox, has no triple click), so that typing replaces the value.
 * @param {import('puppeteer').Page} page
 * @param {string} selector
 */
export async function selectAll(page, selector) {
  await page.click(selector);
  await page.$eval(selector, (n) => /** @type {HTMLInputElement} */ (n).select());
}
