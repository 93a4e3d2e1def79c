// What every demo page must do: load without errors, draw, follow the keyboard, keep its
// state in the URL, hold up under fuzz (setup/fuzz.js: chosen and random states, real slider
// drags), switch language, and say in words when WebGL or an asset is missing. Each page is
// opened once for its checks; the missing-WebGL check needs a page of its own.
import { describe, it, expect } from 'vitest';
import { PAGES } from '../../examples/common/pages.js';
import { baseURL, openPage, usePage } from './setup/page.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { fuzzStates, fuzzDrags } from './setup/fuzz.js';

// The browser's share of the fuzz: the chosen states of setup/fuzz.js, random ones up to STATES,
// and DRAGS real drags per page. A fixed seed per page: a failure replays; change SEED to
// explore other sequences. The state logic alone runs many more cases in Node
// (test/unit/demo-fuzz.test.js).
const STATES = 120;
const DRAGS = 40;
const SAMPLE_EVERY = 30;
const SEED = 0x6a09e667;
// Small enough for SwiftShader to draw quickly, wide enough for the two-column layout.
const FUZZ_VIEW = { width: 860, height: 560 };

const url = (name, hash = '') => `/examples/${name}/index.html${hash}`;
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

describe.each(PAGES.map((p, i) => [p.name, i]))('demo page %s', (name, pageIndex) => {
  // One page for the file's checks of this demo; each check first puts the demo back to its
  // defaults, so none depends on what another left behind.
  const h = usePage(url(name), { width: 1100, height: 700, waitFor: ready });
  const fresh = async () => {
    expect(await waitReady(h.page)).toEqual({ ok: true });
    await h.page.evaluate(() => {
      const { schema } = window.demo;
      const d = {};
      for (const [k, s] of Object.entries(schema)) if (!s.readonly) d[k] = s.default;
      window.demo.set(d);
      document.activeElement instanceof HTMLElement && document.activeElement.blur();
    });
    return h.page;
  };

  it('loads, draws and reports its state', async () => {
    const page = await fresh();
    expect(coverage(await shot(page))).toBeGreaterThan(0.01);
    const state = await page.evaluate(() => ({ ...window.demo.state }));
    expect(Object.keys(state).length).toBeGreaterThan(1);
    const hooks = await page.evaluate(() => ['mesh', 'scene', 'camera', 'renderer'].filter((k) => !window.demo[k]));
    expect(hooks).toEqual([]);
    const glError = await page.evaluate(() => window.demo.renderer.gl.getError());
    expect(glError).toBe(0);
    const katex = await page.$$eval('.formula .katex', (n) => n.length);
    expect(katex).toBeGreaterThan(0);
    expect(h.problems).toEqual([]);
  });

  it('moves with the keyboard on a slider, and the picture follows', async () => {
    const page = await fresh();
    // The first enabled number slider of the lil-gui panel.
    const found = await page.evaluate(() => {
      const sliders = [...document.querySelectorAll('.controls .lil-controller.lil-number')].filter((c) => !c.classList.contains('lil-disabled'));
      const s = sliders.find((c) => c.querySelector('.lil-slider[role="slider"]'));
      if (!s) return null;
      s.querySelector('.lil-slider').id = 'under-test';
      return true;
    });
    expect(found).toBe(true);
    const before = await page.evaluate(() => JSON.stringify(window.demo.state));
    const pic0 = await shot(page);
    await page.focus('#under-test');
    for (let i = 0; i < 3; i++) await page.keyboard.press('PageUp');
    const after = await page.evaluate(() => JSON.stringify(window.demo.state));
    expect(after).not.toBe(before);
    expect(await page.evaluate(() => location.hash)).toMatch(/=/);
    const pic1 = await shot(page);
    expect(diffRatio(pic0, pic1)).toBeGreaterThan(0.0005);
    // A visible focus ring: the focused slider has an outline.
    const outline = await page.$eval('#under-test', (n) => getComputedStyle(n).outlineStyle);
    expect(outline).not.toBe('none');
    expect(h.problems).toEqual([]);
  });

  it('restores its state from the URL hash, and writes it back', async () => {
    const page = await fresh();
    const { hash, expected } = await page.evaluate(() => {
      // Move every writable number off its default, as a student would, then read the link.
      const partial = {};
      for (const [k, spec] of Object.entries(window.demo.schema)) {
        if (spec.readonly || spec.type !== 'number') continue;
        const step = spec.step ?? 1;
        const lo = spec.min ?? 0;
        const hi = spec.max ?? lo + 10;
        partial[k] = lo + Math.round((0.37 * (hi - lo)) / step) * step;
      }
      window.demo.set(partial);
      const expected = {};
      for (const [k, spec] of Object.entries(window.demo.schema)) if (!spec.readonly) expected[k] = window.demo.state[k];
      return { hash: location.hash, expected };
    });
    expect(hash).toMatch(/^#.+=/);
    // The link opened anew: a new document from the URL alone.
    await page.goto('about:blank');
    await page.goto(baseURL() + url(name, hash), { waitUntil: 'load' });
    await page.waitForFunction(ready);
    expect(await waitReady(page)).toEqual({ ok: true });
    const restored = await page.evaluate((keys) => Object.fromEntries(keys.map((k) => [k, window.demo.state[k]])), Object.keys(expected));
    for (const [k, v] of Object.entries(expected)) {
      if (typeof v === 'number') expect(restored[k], k).toBeCloseTo(v, 6);
      else expect(restored[k], k).toBe(v);
    }
    expect(await page.evaluate(() => location.hash)).toBe(hash);
    expect(h.problems).toEqual([]);
  });

  it(`under fuzz: the chosen and ${STATES} random demo.set states, then ${DRAGS} random slider drags`, async () => {
    const page = await fresh();
    await page.setViewport(FUZZ_VIEW);
    try {
      const r = await page.evaluate(fuzzStates, { n: STATES, seed: SEED + pageIndex, sampleEvery: SAMPLE_EVERY });
      expect(r.errors).toEqual([]);
      expect(r.outOfRange).toEqual([]);
      expect(r.nonFinite).toEqual([]);
      expect(r.glError).toBe(0);
      expect(r.chosen).toBeGreaterThan(4);
      expect(r.samples).toHaveLength(Math.floor(r.states / SAMPLE_EVERY));
      for (const s of r.samples) expect(s.coverage, JSON.stringify(s.partial)).toBeGreaterThan(0.002);
      await fuzzDrags(page, { drags: DRAGS, seed: SEED ^ ((pageIndex + 1) * 0x9e3779b9), sampleEvery: 10, viewHeight: FUZZ_VIEW.height });
      const ranges = await page.evaluate(() => {
        const { schema, state } = window.demo;
        return Object.entries(schema)
          .filter(([, s]) => s.type === 'number')
          .filter(([k, s]) => !(state[k] >= (s.min ?? -Infinity) && state[k] <= (s.max ?? Infinity)))
          .map(([k]) => `${k} = ${state[k]}`);
      });
      expect(ranges).toEqual([]);
      expect(h.problems).toEqual([]);
    } finally {
      await page.setViewport({ width: 1100, height: 700 });
    }
  });

  it('shows words, not a blank canvas, when WebGL is missing', async () => {
    const { page, problems, close } = await openPage(url(name), {
      width: 480,
      height: 360,
      waitFor: ready,
      beforeLoad: (p) =>
        p.evaluateOnNewDocument(() => {
          const original = HTMLCanvasElement.prototype.getContext;
          HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
            if (/webgl/.test(type)) return null;
            return original.call(this, type, ...rest);
          };
        }),
    });
    const r = await waitReady(page);
    expect(r.ok).toBe(false);
    const text = await page.$eval('.message', (n) => (n.hidden ? '' : n.textContent));
    expect(text).toMatch(/WebGL/);
    expect(problems).toEqual([]);
    await close();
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
