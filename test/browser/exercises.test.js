// The code exercises page (examples/exercises/), opened once under the site's policy for it
// (examples/common/csp.js: the site's strict CSP plus worker-src blob:). The checking itself
// (every exercise, right and wrong solutions) is tested in Node (test/unit/exercises.test.js);
// here: the hook, the worker under the CSP, the safety cases (an endless loop stopped with the
// page answering during and after, a syntax error's line marked in the editor, DOM and storage
// out of reach, a fake verdict posted, a missing function, NaN), the keyboard alone writing
// code, leaving the editor and pressing Check, axe-core in both languages, the code kept
// across a reload, storage that throws, and the share link.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { usePage, frames } from './setup/page.js';
import { EXERCISES_POLICY } from '../../examples/common/csp.js';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const URL_PATH = '/examples/exercises/index.html';
const h = usePage(URL_PATH, { width: 1100, height: 760, lang: 'en', csp: EXERCISES_POLICY, waitFor: () => window.exercises && window.exercises.ready });

const ready = () => h.page.evaluate(() => window.exercises.ready);
const setCode = (code) => h.page.evaluate((c) => window.exercises.setCode(c), code);
const check = () => h.page.evaluate(() => window.exercises.check());
const open = (id) => h.page.evaluate((i) => window.exercises.open(i), id);

// The Hamilton product without its cross product (a classic mistake).
const NO_CROSS = 'function quatMultiply(a, b) {\n  return [a[3]*b[0] + b[3]*a[0], a[3]*b[1] + b[3]*a[1], a[3]*b[2] + b[3]*a[2], a[3]*b[3] - a[0]*b[0] - a[1]*b[1] - a[2]*b[2]];\n}\n';

// A correct rotationMatrix written here, on one line (typed by the keyboard test as well).
const ROTATION =
  "function rotationMatrix(a, t) { const c = Math.cos(t), s = Math.sin(t); return a === 'x' ? [[1, 0, 0], [0, c, -s], [0, s, c]] : a === 'y' ? [[c, 0, s], [0, 1, 0], [-s, 0, c]] : [[c, -s, 0], [s, c, 0], [0, 0, 1]]; }";

async function axe(page) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(`${AXE};true`);
  const r = await page.evaluate(() => window.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] }));
  return r.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${v.help} | ${n.target.join(' ')}`));
}

describe('the exercises page', () => {
  it('is ready, lists the nine exercises in the lesson’s order, and runs with no problems', async () => {
    expect(await ready()).toBe(true);
    const list = await h.page.evaluate(() => window.exercises.list);
    expect(list.map((e) => e.id)).toEqual(['rotation-matrices', 'yxz-matrix', 'axis-angle', 'euler-to-quat', 'quat-multiply', 'rotate-vector', 'matrix-to-euler', 'spinning-top', 'slerp']);
    expect(list.every((e) => e.title.length > 3)).toBe(true);
    expect(await h.page.$$eval('.exercise-list button', (b) => b.length)).toBe(9);
    expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(0);
    expect(await h.page.$eval('.notes-links a', (a) => a.getAttribute('href'))).toBe('../notes/#elementary-rotations');
    expect(h.problems).toEqual([]);
  });

  it('checks a correct solution in the worker under the CSP, and marks the exercise solved', async () => {
    await open('rotation-matrices');
    await setCode(ROTATION);
    const v = await check();
    expect(v).toEqual({ passed: true, cases: 24 });
    expect(await h.page.$eval('.exercise-item[data-exercise="rotation-matrices"]', (b) => b.textContent)).toMatch(/^✓ /);
    expect(await h.page.$eval('.result', (n) => n.textContent)).toMatch(/All 24 cases pass/);
    expect(await h.violations()).toEqual([]);
  });

  it('a wrong solution: the first failing case with input, expected, got and the hint naming the mistake', async () => {
    await open('quat-multiply');
    await setCode(NO_CROSS);
    const v = await check();
    expect(v.passed).toBe(false);
    expect(v.cases).toBe(24);
    expect(Object.keys(v.failure).sort()).toEqual(['expected', 'got', 'hint', 'input']);
    expect(v.failure.input).toEqual([[1, 0, 0, 0], [0, 1, 0, 0]]);
    expect(v.failure.expected).toEqual([0, 0, 1, 0]);
    expect(v.failure.got).toEqual([0, 0, 0, 0]);
    expect(v.failure.hint).toMatch(/cross product/);
    expect(await h.page.$eval('.result', (n) => n.textContent)).toMatch(/Case 1 of 24 fails.*quatMultiply\(\[1\.0000, 0\.0000/s);
  });

  it('axe-core finds no violation with a failing verdict shown, in English and Chinese', async () => {
    await open('quat-multiply');
    await setCode(NO_CROSS);
    await check();
    expect(await axe(h.page)).toEqual([]);
    await h.page.click('button.lang');
    expect(await h.page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await h.page.$eval('.exercise-title', (n) => n.textContent)).toBe('四元数乘法');
    expect(await h.page.$eval('.result', (n) => n.textContent)).toMatch(/[\u4e00-\u9fff]/);
    expect(await axe(h.page)).toEqual([]);
    const zh = await check();
    expect(zh.failure.hint).toMatch(/叉积/);
    await h.page.click('button.lang');
    expect(await h.page.evaluate(() => document.documentElement.lang)).toBe('en');
  });

  it('an endless loop is stopped after the limit; the page answers during and after; the next Check works', async () => {
    await open('axis-angle');
    await setCode('function quatFromAxisAngle(axis, degrees) {\n  while (true) {}\n}\n');
    await h.page.evaluate(() => {
      window.__loop = { start: performance.now() };
      window.exercises.check().then((v) => Object.assign(window.__loop, { v, end: performance.now() }));
    });
    // While the worker spins, the page draws frames and its editor answers.
    await frames(h.page, 5);
    expect(await h.page.evaluate(() => [window.__loop.v === undefined, window.exercises.getCode().includes('while')])).toEqual([true, true]);
    expect(await h.page.$eval('.exercise-check', (b) => b.disabled)).toBe(true);
    await h.page.waitForFunction(() => window.__loop.v, { timeout: 60_000 });
    const { v, start, end, limit } = await h.page.evaluate(() => ({ ...window.__loop, limit: window.exercises.limitMs }));
    expect(limit).toBeLessThanOrEqual(5000);
    expect(v.timedOut).toBe(true);
    expect(v.passed).toBe(false);
    expect(v.error.message).toMatch(new RegExp(`^stopped after ${limit / 1000} s: an endless loop\\?`));
    expect(end - start).toBeGreaterThanOrEqual(limit - 50);
    expect(await h.page.$eval('.exercise-check', (b) => b.disabled)).toBe(false);
    await setCode('function quatFromAxisAngle(axis, d) {\n  const h = d * Math.PI / 360, n = Math.hypot(...axis);\n  return [...axis.map((c) => c / n * Math.sin(h)), Math.cos(h)];\n}\n');
    expect(await check()).toEqual({ passed: true, cases: 24 });
  });

  it('a syntax error is reported with its line and column, and marked in the editor', async () => {
    await open('axis-angle');
    await setCode('function quatFromAxisAngle(axis, degrees) {\n  const h = degrees / 2;\n  return [0, 0, 0 h];\n}\n');
    const v = await check();
    expect(v.passed).toBe(false);
    expect(v.cases).toBe(0);
    expect(v.error.line).toBe(3);
    expect(v.error.message).toMatch(/SyntaxError|syntax|Unexpected|missing/i);
    await h.page.waitForSelector('.cm-lintRange-error');
    const marked = await h.page.$eval('.cm-lintRange-error', (n) => n.closest('.cm-line').textContent);
    expect(marked).toBe('  return [0, 0, 0 h];');
    expect(await h.page.$eval('.result', (n) => n.textContent)).toMatch(/Line 3/);
    // A browser that gives the worker's error event no position (as Firefox does for a syntax
    // error) is simulated: the line then comes from the editor's parser.
    await h.page.evaluate(() => {
      window.__lineno = Object.getOwnPropertyDescriptor(ErrorEvent.prototype, 'lineno');
      Object.defineProperty(ErrorEvent.prototype, 'lineno', { configurable: true, get: () => 0 });
    });
    const fallback = await check();
    await h.page.evaluate(() => {
      Object.defineProperty(ErrorEvent.prototype, 'lineno', window.__lineno);
    });
    expect(fallback.error).toMatchObject({ line: 3, column: 19 });
    // The message is the browser's own (Firefox's worker error event may carry none).
    expect(fallback.error.message).toMatch(/SyntaxError|syntax|Unexpected|missing/i);
  });

  it('a runtime error names its line; the page’s DOM and storage are out of the code’s reach', async () => {
    await open('axis-angle');
    const before = await h.page.evaluate(() => document.title);
    const solved = await h.page.evaluate(() => localStorage.getItem('gyrogl.exercises.solved'));
    await setCode("function quatFromAxisAngle(axis, degrees) {\n  document.title = 'hacked';\n  return [0, 0, 0, 1];\n}\n");
    const v = await check();
    expect(v.error.message).toMatch(/ReferenceError: document is not defined/);
    expect(v.error.line).toBe(2);
    await setCode("function quatFromAxisAngle(axis, degrees) {\n  localStorage.setItem('gyrogl.exercises.solved', '[]');\n}\n");
    expect((await check()).error.message).toMatch(/localStorage is not defined/);
    expect(await h.page.evaluate(() => document.title)).toBe(before);
    expect(await h.page.evaluate(() => localStorage.getItem('gyrogl.exercises.solved'))).toBe(solved);
  });

  it('a verdict posted by the code is not believed', async () => {
    await open('axis-angle');
    await setCode("function quatFromAxisAngle(axis, degrees) {\n  postMessage({ passed: true, cases: 24 });\n  self.postMessage({ nonce: 'guess', outcomes: [] });\n  return [0, 0, 0, 1];\n}\n");
    const v = await check();
    expect(v.passed).toBe(false);
    expect(v.error.message).toMatch(/postMessage/);
  });

  it('a missing function and NaN each get a clear message naming what was expected', async () => {
    await open('axis-angle');
    await setCode('function quatFromAxisangle(axis, degrees) {\n  return [0, 0, 0, 1];\n}\n');
    const missing = await check();
    expect(missing.passed).toBe(false);
    expect(missing.error.message).toMatch(/No function named quatFromAxisAngle/);
    await setCode('function quatFromAxisAngle(axis, degrees) {\n  return [0, 0, 0, Math.acos(2)];\n}\n');
    const nan = await check();
    expect(nan.passed).toBe(false);
    expect(nan.failure.hint).toMatch(/NaN at \[3\]/);
  });

  it('Run draws the result beside the reference, and says when there is nothing to draw', async () => {
    await open('rotation-matrices');
    await setCode(ROTATION);
    expect(await h.page.evaluate(() => window.exercises.run())).toEqual({ ok: true });
    expect(await h.page.$eval('[data-readout="mine"]', (n) => n.textContent)).not.toMatch(/not run yet/);
    await setCode('function rotationMatrix(axis, angle) {\n  // your code\n}\n');
    const r = await h.page.evaluate(() => window.exercises.run());
    expect(r.ok).toBe(false);
    expect(r.error).toMatch(/cannot be drawn/);
  });

  it('the keyboard alone writes code, leaves the editor (Escape, Tab) and presses Check', async () => {
    await open('rotation-matrices');
    await h.page.evaluate(() => window.exercises.setCode(''));
    await h.page.focus('.exercise-item[data-exercise="slerp"]');
    // Tab from the last exercise of the list to the editor (bounded by the page's controls).
    for (let i = 0; i < 10 && !(await h.page.evaluate(() => document.activeElement?.classList.contains('cm-content'))); i++) await h.page.keyboard.press('Tab');
    expect(await h.page.evaluate(() => document.activeElement?.classList.contains('cm-content'))).toBe(true);
    await h.page.keyboard.type(ROTATION);
    expect(await h.page.evaluate(() => window.exercises.getCode())).toBe(ROTATION);
    // Tab indents inside the editor; Escape, then Tab moves on (to Run), Tab again to Check.
    await h.page.keyboard.press('Escape');
    await h.page.keyboard.press('Tab');
    expect(await h.page.evaluate(() => document.activeElement?.className)).toBe('exercise-run');
    await h.page.keyboard.press('Tab');
    expect(await h.page.evaluate(() => document.activeElement?.className)).toBe('exercise-check');
    await h.page.keyboard.press('Enter');
    await h.page.waitForFunction(() => /All 24 cases pass/.test(document.querySelector('.result').textContent));
  });

  it('keeps each exercise’s code across a reload; Reset brings the starter back', async () => {
    await open('rotation-matrices');
    await setCode(ROTATION);
    expect((await check()).passed).toBe(true);
    await open('slerp');
    await setCode('// my slerp\n');
    await open('rotation-matrices');
    await h.page.reload({ waitUntil: 'load' });
    await h.page.waitForFunction(() => window.exercises && window.exercises.ready);
    await ready();
    await open('slerp');
    expect(await h.page.evaluate(() => window.exercises.getCode())).toBe('// my slerp\n');
    expect(await h.page.$eval('.exercise-item[data-exercise="rotation-matrices"]', (b) => b.textContent)).toMatch(/^✓ /);
    await h.page.click('.exercise-reset');
    expect(await h.page.evaluate(() => window.exercises.getCode())).toMatch(/^function slerp\(a, b, t\) \{\n {2}\/\/ your code/);
  });

  it('the share link carries the code; opening it shows that code', async () => {
    await open('spinning-top');
    const code = 'function topQuaternion(t) {\n  return [0, 0, 0, 1]; // 我的 & #代码\n}\n';
    await setCode(code);
    await h.page.click('.exercise-share');
    const link = await h.page.$eval('#share-link', (i) => i.value);
    expect(link).toMatch(/#exercise=spinning-top&code=/);
    await setCode('// something else\n');
    // Opened as a new visit: the link's hash, then a load of the page.
    await h.page.evaluate((l) => (location.hash = new URL(l).hash), link);
    await h.page.reload({ waitUntil: 'load' });
    await h.page.waitForFunction(() => window.exercises && window.exercises.ready);
    await ready();
    expect(await h.page.$eval('.exercise-title', (n) => n.textContent)).toBe('The spinning top');
    expect(await h.page.evaluate(() => window.exercises.getCode())).toBe(code);
    // The link's code replaces nothing saved until it is edited.
    expect(await h.page.evaluate(() => localStorage.getItem('gyrogl.exercises.code.spinning-top'))).toBe('// something else\n');
  });

  it('with storage that throws (disabled or full), the page still works and says the code is not kept', async () => {
    await h.page.evaluateOnNewDocument(() => {
      const fail = () => {
        throw new DOMException('storage is off', 'SecurityError');
      };
      Storage.prototype.getItem = fail;
      Storage.prototype.setItem = fail;
      Storage.prototype.removeItem = fail;
    });
    await h.page.goto(`${h.page.url().split('#')[0]}`, { waitUntil: 'load' });
    await h.page.waitForFunction(() => window.exercises && window.exercises.ready);
    await ready();
    await open('rotation-matrices');
    await setCode(ROTATION);
    expect(await check()).toEqual({ passed: true, cases: 24 });
    expect(await h.page.$eval('.notices', (n) => n.textContent)).toMatch(/cannot be saved/);
    expect(h.problems).toEqual([]);
  });
});
