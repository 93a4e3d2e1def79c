// The first answer to "does the site work in this browser?": the gallery and every demo page
// of examples/common/pages.js open, become ready, draw, follow demo.set() with their picture
// and the keyboard on a slider, keep gl.getError() clean and say nothing in the console. It
// is the Firefox project's page test and the smoke page of `npm run test:quick` (Chromium, one page); in Chromium the full
// checks of every page are demos.test.js.
import { describe, it, expect } from 'vitest';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';

const ready = () => window.demo && window.demo.ready;

it('the gallery lists every demo page', async () => {
  const { page, problems, close } = await openPage('/examples/index.html', { width: 800, height: 600 });
  const pages = await page.$$eval('.card a', (as) => as.map((a) => a.dataset.page));
  expect(pages).toEqual(PAGES.map((p) => p.name));
  expect(problems).toEqual([]);
  await close();
});

describe.each(PAGES.map((p) => p.name))('demo page %s', (name) => {
  it('is ready, draws, and follows set() with its picture', async () => {
    const { page, problems, close } = await openPage(`/examples/${name}/index.html`, { width: 800, height: 560, waitFor: ready });
    expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    const before = await shot(page);
    expect(coverage(before)).toBeGreaterThan(0.01);
    // Every writable number moved a third of its range away from where it is.
    const { partial, changed } = await page.evaluate(() => {
      const { schema, state } = window.demo;
      const partial = {};
      for (const [k, s] of Object.entries(schema)) {
        if (s.readonly || s.type !== 'number') continue;
        const lo = s.min ?? 0;
        const hi = s.max ?? lo + 10;
        const step = s.step ?? 1;
        const v = state[k] + Math.round((hi - lo) / 3 / step) * step;
        partial[k] = v > hi ? v - (hi - lo) / 1.5 : v;
      }
      const old = { ...state };
      window.demo.set(partial);
      return { partial, changed: Object.keys(partial).filter((k) => window.demo.state[k] !== old[k]) };
    });
    expect(changed.length, JSON.stringify(partial)).toBeGreaterThan(0);
    const after = await shot(page);
    expect(diffRatio(before, after), JSON.stringify(partial)).toBeGreaterThan(0.0005);
    expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
    // The keyboard moves the first enabled slider (lil-gui's, with its ARIA role).
    const slider = await page.$('.controls .lil-controller.lil-number:not(.lil-disabled) .lil-slider[role="slider"]');
    expect(slider).not.toBeNull();
    const was = await page.evaluate(() => JSON.stringify(window.demo.state));
    const atMax = await slider.evaluate((n) => Number(n.getAttribute('aria-valuenow')) >= Number(n.getAttribute('aria-valuemax')));
    await slider.focus();
    await page.keyboard.press(atMax ? 'PageDown' : 'PageUp');
    expect(await page.evaluate(() => JSON.stringify(window.demo.state))).not.toBe(was);
    expect(problems).toEqual([]);
    await close();
  });
});
