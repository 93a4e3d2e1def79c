// What the tests of the demo pages (test/browser/demo-*.test.js) share: opening a page once for
// a file, the first check of every page (it draws, typesets its formulas and links the notes,
// with no problems), a seeded random sequence so that every run drives the same poses, and
// comparing quaternions up to sign. The closed forms they compare against: test/oracles.js.
import { afterAll, beforeAll, expect } from 'vitest';
import { openPage } from './page.js';
import { shot, coverage } from './pixels.js';

/** Runs in the page: true once the demo has started (then `await window.demo.ready`). */
export const ready = () => window.demo && window.demo.ready;

/**
 * Opens examples/<name>/index.html (at `hash`, a shared link's pose, with or without its '#',
 * when given; 1000x700 unless `options` say otherwise) and waits until window.demo.ready has
 * resolved. Returns openPage's handle.
 * @param {string} name
 * @param {{ hash?: string } & Parameters<typeof openPage>[1]} [options]
 */
export async function openDemo(name, { hash = '', ...options } = {}) {
  const fragment = hash.replace(/^#/, '');
  const url = `/examples/${name}/index.html${fragment ? `#${fragment}` : ''}`;
  const h = await openPage(url, { width: 1000, height: 700, waitFor: ready, ...options });
  await h.page.evaluate(() => window.demo.ready);
  return h;
}

/**
 * {@link openDemo} before the file's tests and closed after them; the handle returned is
 * filled in when the page is ready.
 * @param {string} name
 * @param {Parameters<typeof openDemo>[1]} [options]
 * @returns {Awaited<ReturnType<typeof openDemo>>}
 */
export function useDemo(name, options) {
  const h = /** @type {any} */ ({});
  beforeAll(async () => Object.assign(h, await openDemo(name, options)));
  afterAll(() => h.close?.());
  return h;
}

/**
 * Sets the demo's state (`window.demo.set(state)`) and returns what `read(window.demo)` returns,
 * both in one evaluation, so that no frame of the page runs between the change and the reading.
 * `read` runs in the page (its source is sent there): it may use its argument and the page's
 * globals, nothing of the test's scope. `state` travels as JSON (finite numbers, strings, booleans).
 * @template T
 * @param {{ page: import('puppeteer').Page }} h
 * @param {Record<string, unknown>} state
 * @param {(demo: any) => T} read
 * @returns {Promise<T>}
 */
export function readAfterSet(h, state, read) {
  return h.page.evaluate(`((d) => { d.set(${JSON.stringify(state)}); return (${read})(d); })(window.demo)`);
}

/**
 * The page drew the airplane (over 2 % of the screenshot is not background), typeset more than
 * `formulas` formulas, links each of `notes` (anchors of the Notes page) from its notes links or
 * readout labels, and reported no problem.
 * @param {{ page: import('puppeteer').Page, problems: string[] }} h
 * @param {{ formulas: number, notes?: string[] }} expected
 */
export async function expectDrawnWithNotes(h, { formulas, notes = [] }) {
  expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
  expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(formulas);
  const links = await h.page.$$eval('.notes-links a, .readout-label a', (as) => as.map((a) => a.getAttribute('href')));
  for (const a of notes) expect(links).toContain(`../notes/#${a}`);
  expect(h.problems).toEqual([]);
}

/**
 * The end of a test that opened a page of its own: forgets the language the page stored (so that
 * pages opened after it start in English), expects that it reported no problem, and closes it.
 * @param {{ page: import('puppeteer').Page, problems: string[], close: () => Promise<void> }} p
 */
export async function expectCleanClose(p) {
  await p.page.evaluate(() => localStorage.removeItem('gyrogl.lang'));
  expect(p.problems).toEqual([]);
  await p.close();
}

/**
 * The Park-Miller sequence in (0, 1) from `seed`: random-looking poses, the same on every run.
 * @param {number} seed  an integer in [1, 2^31 - 2]
 */
export function seededRandom(seed) {
  let s = seed;
  return () => (s = (s * 16807) % 2147483647) / 2147483647;
}

/**
 * q and −q are the same rotation: `got`, turned to the sign of `want`, equals it to `digits` decimals.
 * @param {number[]} got
 * @param {number[]} want
 * @param {number} [digits]
 */
export function expectSameRotation(got, want, digits = 12) {
  const s = Math.sign(got[0] * want[0] + got[1] * want[1] + got[2] * want[2] + got[3] * want[3]) || 1;
  got.forEach((c, i) => expect(c * s).toBeCloseTo(want[i], digits));
}
