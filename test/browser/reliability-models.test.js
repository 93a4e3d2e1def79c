// A bad airplane model in a real demo: the euler page is opened with /assets/airplane.json
// replaced (puppeteer request interception) by files of the bad-model corpus
// (test/fixtures/bad-models/, expected.json) and by HTTP errors. The page must stay usable:
// the documented ModelError is shown in words (file, field, index), the sliders and the
// language toggle still respond, and nothing is thrown uncaught or logged as an error.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { openPage } from './setup/page.js';

const DIR = new URL('../fixtures/bad-models/', import.meta.url);
const manifest = JSON.parse(readFileSync(new URL('expected.json', DIR), 'utf8'));
const EULER = '/examples/euler/index.html';

// One of each kind of fault (the unit test runs the whole corpus through loadModel).
const CASES = [
  'truncated.json',
  'null-in-array.json',
  'nan-bare.json',
  'infinity-string.json',
  'length-not-multiple.json',
  'vertex-count-short-normal.json',
  'index-out-of-range.json',
  'empty-position.json',
  'top-level-array.json',
  'bom-then-bad-length.json',
  'utf16le-bom.json',
  'html-error-page.json',
  'deep-nesting.json',
  'html-404.json',
];

const MODEL = '/assets/airplane.json';

/** Opens the euler page with the airplane model answered by `answer`; collects problems. */
async function openWithModel(answer, { width = 1100, height = 700 } = {}) {
  const handle = await openPage(EULER, {
    width,
    height,
    intercept: (url) => (url.endsWith(MODEL) ? answer : null),
    waitFor: () => window.demo && window.demo.ready,
  });
  // Nothing hangs: ready settles, whatever the model is (the test's timeout is the bound).
  const ready = await handle.page.evaluate(() => window.demo.ready);
  const modelURL = () => [...handle.answered].find((u) => u.endsWith(MODEL)) ?? '';
  return { ...handle, ready, modelURL };
}

/** Drags the lil-gui slider of `param` with the real mouse from its centre by dx pixels. */
async function drag(page, param, dx) {
  const box = await page.evaluate((p) => {
    const rows = [...document.querySelectorAll('.lil-controller')];
    const row = rows.find((r) => r.querySelector('.lil-name')?.textContent.startsWith(p));
    const r = row.querySelector('.lil-slider').getBoundingClientRect();
    return { x: r.x, y: r.y, w: r.width, h: r.height };
  }, param);
  const y = box.y + box.h / 2;
  await page.mouse.move(box.x + box.w / 2, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.w / 2 + dx, y, { steps: 5 });
  await page.mouse.up();
}

describe('the euler page with a bad model stays usable', () => {
  for (const name of CASES) {
    const spec = manifest[name];
    it(name, async () => {
      const bytes = readFileSync(new URL(spec.file ?? name, DIR));
      const status = spec.status ?? 200;
      const { page, problems, ready, modelURL, close } = await openWithModel({
        status,
        contentType: 'application/json',
        body: bytes,
      });
      const url = modelURL();
      expect(url).toMatch(/\/assets\/airplane\.json$/);
      // The documented error, in words, on the page.
      expect(ready.ok).toBe(false);
      const err = await page.evaluate(() => {
        const e = window.demo.error;
        return { name: e?.name, url: e?.url, field: e?.field, index: e?.index, message: e?.message };
      });
      expect(err).toMatchObject({ name: 'ModelError', url, field: spec.field, index: spec.index });
      expect(err.message.startsWith(`${url}: `)).toBe(true);
      expect(err.message.slice(url.length + 2)).toMatch(new RegExp(spec.message));
      const shown = await page.$eval('.message', (n) => ({
        hidden: n.hidden,
        text: n.textContent,
        role: n.getAttribute('role'),
      }));
      expect(shown.hidden).toBe(false);
      expect(shown.role).toBe('alert');
      expect(shown.text).toBe(`The demo could not start: ${err.message}`);
      if (spec.field !== null) {
        expect(shown.text).toContain(spec.index === null ? `${spec.field}:` : `${spec.field}[${spec.index}]`);
      }
      // The sliders still respond, to the mouse and to the keyboard.
      const before = await page.evaluate(() => window.demo.state.alpha);
      await drag(page, 'alpha', 60);
      const dragged = await page.evaluate(() => window.demo.state.alpha);
      expect(dragged).toBeGreaterThan(before);
      await page.focus('.lil-controller .lil-slider');
      await page.keyboard.press('ArrowRight');
      expect(await page.evaluate(() => window.demo.state.alpha)).toBe(dragged + 1);
      const box = await page.evaluate(() => document.querySelector('.lil-controller input').value);
      expect(Number(box)).toBe(dragged + 1);
      // demo.set too, and the language toggle.
      expect(await page.evaluate(() => window.demo.set({ beta: 45 }).beta)).toBe(45);
      await page.click('button.lang');
      expect(await page.$eval('h1', (n) => n.textContent)).toBe('欧拉角');
      await page.click('button.lang');
      expect(problems).toEqual([]);
      await close();
    });
  }

  it('a server error and an abandoned connection are said in words too', async () => {
    for (const [answer, pattern] of [
      [{ status: 500, contentType: 'text/plain', body: 'boom' }, /airplane\.json: HTTP 500/],
      [{ status: 503, contentType: 'text/html', body: '<h1>busy</h1>' }, /airplane\.json: HTTP 503/],
      ['abort', /airplane\.json: network error: /],
    ]) {
      const { page, problems, ready, close } = await openWithModel(answer);
      expect(ready.ok).toBe(false);
      expect(await page.$eval('.message', (n) => n.textContent)).toMatch(pattern);
      expect(problems).toEqual([]);
      await close();
    }
  });
});
