// What every demo page of examples/common/pages.js must do, checked on the page its own test
// file (test/browser/demo-<name>.test.js) already has open, so a page is loaded once for it
// all: it loads, draws and reports its state; follows the keyboard; keeps its state in the
// URL, and a page opened from a link draws the golden pictures (setup/golden.js); holds up under fuzz (setup/fuzz.js: chosen and random states, real slider drags);
// draws the same after a WebGL context loss; passes axe-core in both languages with sliders
// that work from the keyboard; links to the Notes at sections they have and to the API
// reference; draws its text with the shipped fonts only (setup/fonts.js); and says in words
// when WebGL is missing (a page of its own).
// demos.test.js checks that every listed page's file calls everyDemoPage.
import { describe, it, expect } from 'vitest';
import { PAGES } from '../../../examples/common/pages.js';
import { openPage, frames } from './page.js';
import { shot, diffRatio, coverage } from './pixels.js';
import { runFuzzStates, fuzzDrags } from './fuzz.js';
import { loseAndRestore } from './gl-loss.js';
import { axe, keyboardOnly } from './axe.js';
import { expectShippedFonts } from './fonts.js';
import { notesAnchors } from './notes-anchors.js';
import { GOLDEN_STATES, GOLDEN_VIEW, expectGolden } from './golden.js';

// The browser's share of the fuzz: the chosen states of setup/fuzz.js, random ones up to STATES,
// and DRAGS real drags per page. A fixed seed per page: a failure replays; change SEED to
// explore other sequences. The state logic alone runs many more cases in Node
// (test/unit/demo-fuzz.test.js).
const STATES = 60;
const DRAGS = 16;
const SAMPLE_EVERY = 20;
const SEED = 0x6a09e667;
// Small enough for SwiftShader to draw quickly, wide enough for the two-column layout.
const FUZZ_VIEW = { width: 860, height: 560 };

const VIEW = { width: 1100, height: 700 };
const NOTES_ANCHORS = notesAnchors();
const url = (name, hash = '') => `/examples/${name}/index.html${hash}`;
const ready = () => window.demo && window.demo.ready;
const waitReady = (page) => page.evaluate(() => window.demo.ready);

/**
 * Declares the every-page checks of demo `name` (a describe block), run on the page `handle`
 * returns: the page the calling file opened (in beforeAll) for its own tests.
 * @param {string} name  a page of examples/common/pages.js
 * @param {() => { page: import('puppeteer').Page, problems: string[] }} handle
 */
export function everyDemoPage(name, handle) {
  const pageIndex = PAGES.findIndex((p) => p.name === name);
  if (pageIndex < 0) throw new Error(`everyDemoPage: "${name}" is not a page of examples/common/pages.js`);
  const { thumbState = {} } = PAGES[pageIndex];
  const h = {
    get page() {
      return handle().page;
    },
    get problems() {
      return handle().problems;
    },
  };

  describe(`what every demo page does (${name})`, () => {
  // Each check first brings the page to its usual size and the demo to its defaults, in
  // English, so that none depends on what the file's other tests left behind.
  const fresh = async () => {
    await h.page.bringToFront();
    await h.page.setViewport(VIEW);
    expect(await waitReady(h.page)).toEqual({ ok: true });
    if ((await h.page.evaluate(() => document.documentElement.lang)) !== 'en') await h.page.click('button.lang');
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
    // It links to the Notes, at sections the Notes page has, and to the API reference.
    const notes = await page.$$eval('a', (as) => as.map((a) => a.href).filter((href) => href.includes('/notes/')));
    expect(notes).toContain(new URL('../notes/index.html', page.url()).href);
    for (const href of notes) {
      const anchor = new URL(href).hash.slice(1);
      if (anchor) expect(NOTES_ANCHORS.has(anchor), `${name} links to notes/#${anchor}`).toBe(true);
    }
    expect(await page.$eval('header a.api', (a) => a.href)).toBe(new URL('../api/index.html', page.url()).href);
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

  const golden = GOLDEN_STATES[name] ? `; from the defaults there, its ${GOLDEN_STATES[name].length} golden pictures` : '';
  it(`restores its state from the URL hash, and writes it back${golden}`, async () => {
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
    // The link opened anew, as a student who was sent it would: a fresh page from the URL alone.
    const second = await openPage(url(name, hash), { ...GOLDEN_VIEW, lang: 'en', waitFor: ready });
    try {
      expect(await waitReady(second.page)).toEqual({ ok: true });
      const restored = await second.page.evaluate((keys) => Object.fromEntries(keys.map((k) => [k, window.demo.state[k]])), Object.keys(expected));
      for (const [k, v] of Object.entries(expected)) {
        if (typeof v === 'number') expect(restored[k], k).toBeCloseTo(v, 6);
        else expect(restored[k], k).toBe(v);
      }
      expect(await second.page.evaluate(() => location.hash)).toBe(hash);
      // A page opened anew, whose camera nothing has moved: the golden pictures (setup/golden.js).
      if (GOLDEN_STATES[name]) await expectGolden(second.page, name);
      expect(second.problems).toEqual([]);
    } finally {
      await second.close();
    }
    expect(h.problems).toEqual([]);
  });

  it(`under fuzz: the chosen and ${STATES} random demo.set states, then ${DRAGS} random slider drags`, async () => {
    const page = await fresh();
    await page.setViewport(FUZZ_VIEW);
    try {
      const r = await runFuzzStates(page, { n: STATES, seed: SEED + pageIndex, sampleEvery: SAMPLE_EVERY });
      expect(r.errors).toEqual([]);
      expect(r.outOfRange).toEqual([]);
      expect(r.nonFinite).toEqual([]);
      expect(r.glError).toBe(0);
      expect(r.chosen).toBeGreaterThan(4);
      expect(r.samples).toHaveLength(Math.floor(r.states / SAMPLE_EVERY));
      for (const s of r.samples) expect(s.coverage, JSON.stringify(s.partial)).toBeGreaterThan(0.002);
      await fuzzDrags(page, { drags: DRAGS, seed: SEED ^ ((pageIndex + 1) * 0x9e3779b9), sampleEvery: 8, viewHeight: FUZZ_VIEW.height });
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
      await page.setViewport(VIEW);
    }
  });

  it('draws the same canvas after a WebGL context loss and restore as before', async () => {
    const page = await fresh();
    // The gallery's pose (spinning-top paused at a time, so nothing moves between the shots).
    await page.evaluate((s) => window.demo.set(s), thumbState);
    await frames(page, 3);
    const canvasShot = () => shot(page, 'canvas.view');
    const before = await canvasShot();
    const r = await loseAndRestore(page, () => window.demo.renderer.gl);
    expect(r).toEqual({ lostNow: true, lostAfter: false });
    await frames(page, 3);
    expect(diffRatio(before, await canvasShot())).toBeLessThanOrEqual(0.001);
    expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
    expect(h.problems).toEqual([]);
  });

  it('has no WCAG 2.1 A/AA violation (axe-core) in English and Chinese; its sliders work from the keyboard', async () => {
    const page = await fresh();
    await page.evaluate(() => document.fonts.ready.then(() => true));
    expect(await axe(page), 'en').toEqual([]);
    await page.click('button.lang');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await axe(page), 'zh').toEqual([]);
    await keyboardOnly(page);
    expect(h.problems).toEqual([]);
  });

  it('draws all its text with the shipped fonts, in English and in Chinese', async () => {
    const page = await fresh();
    // A playing page rewrites its readouts every frame, and DevTools' node ids go stale.
    await page.evaluate(() => 'playing' in window.demo.state && window.demo.set({ playing: false }));
    await expectShippedFonts(page);
    expect(h.problems).toEqual([]);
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
}
