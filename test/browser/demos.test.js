// The site as a whole: the gallery links every demo; every demo page has its own test file
// that runs the every-page checks (setup/every-page.js) on its page; the language choice
// carries over to the next page; a missing asset is said in words; the canvas follows the
// device pixel ratio and the window's size.
import { describe, it, expect } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';
import { shot, coverage } from './setup/pixels.js';

const url = (name) => `/examples/${name}/index.html`;
const waitReady = (page) => page.evaluate(() => window.demo.ready);
const ready = () => window.demo && window.demo.ready;

describe('gallery', () => {
  it('links every demo with a thumbnail and a line of text', async () => {
    const { page, problems, close } = await openPage('/examples/index.html', { width: 1200, height: 900 });
    const cards = await page.$$eval('.card a', (as) =>
      as.map((a) => ({ page: a.dataset.page, href: a.getAttribute('href'), text: a.textContent, img: a.querySelector('img').src })),
    );
    expect(cards.map((c) => c.page)).toEqual(PAGES.map((p) => p.name));
    for (const c of cards) {
      expect(c.text.length).toBeGreaterThan(40);
      const res = await page.evaluate((src) => fetch(src).then((r) => [r.status, r.headers.get('content-type')]), c.img);
      expect(res[0]).toBe(200);
      expect(res[1]).toMatch(/image\/png/);
    }
    expect(problems).toEqual([]);
    await close();
  });
});

describe('every page of the gallery', () => {
  it('has its own test file, which runs the every-page checks on its page', () => {
    for (const { name } of PAGES) {
      const file = fileURLToPath(new URL(`./demo-${name}.test.js`, import.meta.url));
      expect(existsSync(file), `test/browser/demo-${name}.test.js`).toBe(true);
      expect(readFileSync(file, 'utf8'), `test/browser/demo-${name}.test.js`).toMatch(/\beveryDemoPage\(\s*'[\w-]+'/);
    }
  });
});

describe('language toggle', () => {
  it('switches to Chinese and remembers it on the next page', async () => {
    const { page, problems, close } = await openPage(url('euler'), { width: 1100, height: 700, waitFor: ready });
    await waitReady(page);
    const en = await page.$eval('.explain', (n) => n.textContent);
    await page.click('button.lang');
    const zh = await page.$eval('.explain', (n) => n.textContent);
    expect(zh).not.toBe(en);
    expect(zh).toMatch(/[\u4e00-\u9fff]/);
    await page.goto(page.url().replace('/euler/', '/axis-angle/'), { waitUntil: 'load' });
    await page.waitForFunction(ready);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await page.$eval('.explain', (n) => n.textContent)).toMatch(/[\u4e00-\u9fff]/);
    expect(problems).toEqual([]);
    await close();
  });
});

describe('a missing asset', () => {
  it('is said in words on the euler page', async () => {
    const { page, problems, close } = await openPage(url('euler'), {
      waitFor: ready,
      intercept: (u) => (u.includes('airplane.json') ? { status: 404, contentType: 'text/plain', body: 'not here' } : null),
    });
    const r = await waitReady(page);
    expect(r.ok).toBe(false);
    const text = await page.$eval('.message', (n) => n.textContent);
    expect(text).toMatch(/airplane\.json/);
    expect(text).toMatch(/404/);
    expect(problems).toEqual([]);
    await close();
  });
});

describe('the canvas', () => {
  it('fills its area at the device pixel ratio, and follows a resize', async () => {
    const { page, problems, close } = await openPage(url('euler'), { width: 1000, height: 640, deviceScaleFactor: 2, waitFor: ready });
    await waitReady(page);
    const size = () =>
      page.$eval('canvas.view', (c) => {
        const stage = c.parentElement.getBoundingClientRect();
        return { w: c.width, h: c.height, cssW: Math.floor(stage.width), cssH: Math.floor(stage.height) };
      });
    let s = await size();
    expect(s.w).toBe(s.cssW * 2);
    expect(s.h).toBe(s.cssH * 2);
    await page.setViewport({ width: 1200, height: 700, deviceScaleFactor: 1 });
    await page.waitForFunction(() => {
      const c = document.querySelector('canvas.view');
      return c.width === Math.floor(c.parentElement.getBoundingClientRect().width);
    });
    s = await size();
    expect(s.w).toBe(s.cssW);
    expect(coverage(await shot(page))).toBeGreaterThan(0.01);
    expect(problems).toEqual([]);
    await close();
  });
});
