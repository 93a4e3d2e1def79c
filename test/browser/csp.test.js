// The built site under a strict Content-Security-Policy. `vite build` (the project's
// vite.config.js, outDir overridden to a temp folder) is served twice:
// 1. by `vite preview` (preview() API, 127.0.0.1, a free port) with the header
//    Content-Security-Policy: default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'
//    (examples/common/csp.js; the exercises page adds worker-src blob: for its worker)
//    — the gallery loads with zero 'securitypolicyviolation' events and no console errors; a
//    deliberate inline script and eval prove that the policy is enforced and the listener hears;
//    the exercises page checks a solution in its worker (the built, minified harness);
// 2. by a tiny node:http static server under /some/base/ (same header), which proves that the
//    relative base ('./') works when the site is not at the root of its host: there, the
//    gallery and every page of examples/common/pages.js load with zero violations, no console
//    errors, demo.ready resolving ok and a back link to the gallery. (Each page is loaded once,
//    under the base, the stricter of the two servers.)
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { build, preview } from 'vite';
import { createServer } from 'node:http';
import { mkdtempSync, rmSync, readFileSync, statSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, extname, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PAGES } from '../../examples/common/pages.js';
import { SITE_POLICY, policyFor } from '../../examples/common/csp.js';
import { openPage } from './setup/page.js';
import { shot, coverage } from './setup/pixels.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const CSP = SITE_POLICY;
const BASE = '/some/base/';

let outDir;
let previewServer;
let previewURL;
let staticServer;
let staticURL;

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

/** Serves `dir` under `base` only (anything else is a 404), with the CSP header. */
function serveUnder(dir, base) {
  return createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (!path.startsWith(base)) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not under the base path');
      return;
    }
    let file = normalize(join(dir, path.slice(base.length)));
    if (!(file + sep).startsWith(dir + sep) && file !== dir) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
      return;
    }
    res.writeHead(200, {
      'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
      'content-security-policy': policyFor(path.slice(base.length - 1)),
    });
    res.end(readFileSync(file));
  });
}

beforeAll(async () => {
  outDir = mkdtempSync(join(tmpdir(), 'gyrogl-csp-'));
  await build({
    configFile: resolve(ROOT, 'vite.config.js'),
    logLevel: 'error',
    build: { outDir, emptyOutDir: true },
  });
  previewServer = await preview({
    configFile: resolve(ROOT, 'vite.config.js'),
    logLevel: 'error',
    build: { outDir },
    // Each document's policy by its path (vite's preview.headers would give all the same one).
    plugins: [
      {
        name: 'csp-header',
        configurePreviewServer: (server) =>
          void server.middlewares.use((req, res, next) => {
            res.setHeader('Content-Security-Policy', policyFor(new URL(req.url, 'http://x').pathname));
            next();
          }),
      },
    ],
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  previewURL = `http://127.0.0.1:${previewServer.httpServer.address().port}/`;
  staticServer = serveUnder(outDir, BASE);
  await new Promise((r) => staticServer.listen(0, '127.0.0.1', r));
  staticURL = `http://127.0.0.1:${staticServer.address().port}${BASE}`;
}, 240_000);

afterAll(async () => {
  await previewServer?.close();
  await new Promise((r) => (staticServer ? staticServer.close(r) : r()));
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

/** Opens `url` counting failed or non-2xx responses too (openPage records the rest). */
const open = (url, { width = 1100, height = 800 } = {}) => openPage(url, { width, height, httpErrors: true });

/** Checks a demo page: CSP header, ready ok, drawn, no violations or problems. */
async function checkDemo(base, name) {
  const { page, problems, response, violations, close } = await open(`${base}${name}/index.html`);
  expect(response.status()).toBe(200);
  expect(response.headers()['content-security-policy']).toBe(policyFor(`/${name}/index.html`));
  await page.waitForFunction(() => window.demo && window.demo.ready);
  expect(await page.evaluate(() => window.demo.ready), name).toEqual({ ok: true });
  // KaTeX (fonts, inline styles) and lil-gui (an injected <style>) have run by now.
  expect(await page.$$('.formula .katex')).not.toHaveLength(0);
  expect(await page.$$('.lil-gui')).not.toHaveLength(0);
  expect(coverage(await shot(page)), name).toBeGreaterThan(0.01);
  // Let late work (the fonts, the first animation frames) happen before counting.
  await page.evaluate(() => document.fonts.ready.then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));
  expect(await violations(), name).toEqual([]);
  expect(problems, name).toEqual([]);
  const back = await page.$eval('a.back', (a) => a.href);
  await close();
  return { back };
}

describe('the built site under vite preview with a strict CSP', () => {
  it('the gallery: no violations, every card and thumbnail', async () => {
    const { page, problems, response, violations, close } = await open(previewURL, { width: 1200, height: 2400 });
    expect(response.headers()['content-security-policy']).toBe(CSP);
    const cards = await page.$$eval('.card a', (as) => as.map((a) => a.href));
    expect(cards).toEqual(PAGES.map((p) => `${previewURL}${p.name}/index.html`));
    // The thumbnails (lazy images) are loaded from the built assets.
    await page.waitForFunction(() => [...document.images].every((i) => i.complete && i.naturalWidth > 0));
    expect(await violations()).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });

  it('exercises: the worker runs the student’s code under the page’s policy, with no violation', async () => {
    const { page, problems, response, violations, close } = await open(`${previewURL}exercises/index.html`);
    expect(response.headers()['content-security-policy']).toMatch(/; worker-src blob:$/);
    await page.waitForFunction(() => window.exercises && window.exercises.ready);
    await page.evaluate(() => window.exercises.ready);
    await page.evaluate(() => window.exercises.open('slerp'));
    await page.evaluate(() => window.exercises.setCode('function slerp(a, b, t) {\n  return b;\n}\n'));
    const v = await page.evaluate(() => window.exercises.check());
    expect(v.passed).toBe(false);
    expect(v.failure.input).toEqual([[0, 0, 0, 1], [0, Math.SQRT1_2, 0, Math.SQRT1_2], 0.25]);
    // The student's code cannot eval in its worker either: the worker inherits the policy.
    await page.evaluate(() => window.exercises.setCode("function slerp(a, b, t) {\n  return new Function('return [0, 0, 0, 1]')();\n}\n"));
    const blocked = await page.evaluate(() => window.exercises.check());
    expect(blocked.error.message).toMatch(/EvalError|unsafe-eval|Content Security Policy|call to Function\(\) blocked/i);
    expect(problems).toEqual([]);
    const seen = await violations();
    expect(seen.every((line) => /^script-src|eval/.test(line)), seen.join('\n')).toBe(true);
    await close();
  });

  it('the policy is enforced and heard: an inline script and eval are blocked and reported', async () => {
    const { page, violations, close } = await open(`${previewURL}euler/index.html`);
    await page.waitForFunction(() => window.demo && window.demo.ready);
    // Strings, so that the test's own code has no eval in it (and no transform touches them).
    const ran = await page.evaluate(
      "(() => { window.__inline = false; const s = document.createElement('script'); s.textContent = 'window.__inline = true'; document.head.appendChild(s); return window.__inline; })()",
    );
    expect(ran).toBe(false);
    // A string timer is compiled in the page's own realm, where the policy forbids eval.
    await page.evaluate("(() => { window.__timer = false; setTimeout('window.__timer = true', 0); })()");
    await page.waitForFunction(() => window.__csp.length >= 2);
    // A later timer of the page runs after the string timer would have: no waiting on the clock.
    await page.evaluate(() => new Promise((r) => setTimeout(r, 0)));
    expect(await page.evaluate(() => window.__timer)).toBe(false);
    const seen = await violations();
    expect(seen.some((v) => /^script-src/.test(v) && /inline/.test(v)), seen.join('\n')).toBe(true);
    expect(seen.some((v) => /^script-src/.test(v) && /eval/.test(v)), seen.join('\n')).toBe(true);
    await close();
  });
});

describe(`the built site under a non-root base path (${BASE})`, () => {
  it('the static server serves only under the base', async () => {
    const res = await fetch(staticURL.replace(BASE, '/') + 'index.html');
    expect(res.status).toBe(404);
  });

  it('the gallery links and thumbnails resolve under the base', async () => {
    const { page, problems, violations, close } = await open(staticURL, { width: 1200, height: 2400 });
    const cards = await page.$$eval('.card a', (as) => as.map((a) => a.href));
    expect(cards).toEqual(PAGES.map((p) => `${staticURL}${p.name}/index.html`));
    await page.waitForFunction(() => [...document.images].every((i) => i.complete && i.naturalWidth > 0));
    const srcs = await page.evaluate(() => [...document.images].map((i) => i.src));
    for (const s of srcs) expect(s.startsWith(staticURL)).toBe(true);
    expect(await violations()).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });

  for (const { name } of PAGES) {
    it(`${name} works under the base`, async () => {
      const { back } = await checkDemo(staticURL, name);
      expect(back).toBe(`${staticURL}index.html`);
    });
  }
});
