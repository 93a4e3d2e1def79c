// Accessibility of every page (the gallery and each page of examples/common/pages.js, so a
// new page is checked as soon as it is listed), in English and in Chinese:
// 1. axe-core (node_modules/axe-core) finds no violation of the WCAG 2.1 A and AA rules;
// 2. with the keyboard only, Tab reaches every shown slider and the arrow keys change its value.
import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

// The demo pages of pages.js, and every other examples/<name>/index.html (the Notes page).
const EXAMPLES = fileURLToPath(new URL('../../examples/', import.meta.url));
const others = readdirSync(EXAMPLES)
  .filter((n) => existsSync(join(EXAMPLES, n, 'index.html')) && !PAGES.some((p) => p.name === n))
  .map((n) => ({ name: n, path: `/examples/${n}/index.html`, ready: () => document.querySelector('h1')?.textContent }));
const TARGETS = [
  { name: 'the gallery', path: '/examples/index.html', ready: () => document.querySelector('.card h2')?.textContent },
  ...PAGES.map((p) => ({ name: p.name, path: `/examples/${p.name}/index.html`, ready: () => window.demo && window.demo.ready, demo: true })),
  ...others,
];

/** One readable line per failing node: rule, impact, what it wants, where, and why it failed. */
function describeViolations(violations) {
  return violations.flatMap((v) =>
    v.nodes.map((n) => `${v.id} (${v.impact}): ${v.help} | ${n.target.join(' ')} | ${n.failureSummary.replace(/\s+/g, ' ')}`),
  );
}

async function open(path, lang, ready) {
  const handle = await openPage(path, { width: 1100, height: 800, lang, waitFor: ready });
  await handle.page.evaluate(() => (window.demo ? window.demo.ready : null));
  await handle.page.evaluate(() => document.fonts.ready.then(() => true));
  return handle;
}

/** Runs axe-core's WCAG 2.1 A/AA rules on the page as it is; returns one line per failing node. */
async function axe(page) {
  // Evaluated by the test driver, not added as a <script>, so the page's CSP is not involved.
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(`${AXE};true`);
  const result = await page.evaluate(
    (tags) => window.axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] }),
    TAGS,
  );
  return describeViolations(result.violations);
}

/** Tabs through the page; every enabled slider must be reached and move with an arrow key. */
async function keyboardOnly(page) {
  const sliders = await page.$$eval('[role=slider]', (els) =>
    els
      // Disabled and hidden controls (a parameter the page's current state does not use) are not expected.
      .filter((e) => !e.closest('.lil-disabled') && e.getClientRects().length > 0)
      .map((e, i) => {
        e.dataset.keyboardTest = String(i);
        return document.getElementById(e.getAttribute('aria-labelledby'))?.textContent ?? `slider ${i}`;
      }),
  );
  expect(sliders.length).toBeGreaterThan(0);
  // The walk is bounded by the number of focusable things on the page, not by time.
  const focusable = await page.$$eval('a[href], button, input, select, textarea, [tabindex]', (els) => els.length);
  const moved = new Map();
  await page.evaluate(() => document.activeElement instanceof HTMLElement && document.activeElement.blur());
  for (let i = 0; i < focusable + 2 && moved.size < sliders.length; i++) {
    // A code editor (CodeMirror) takes Tab to indent; Escape, then Tab leaves it, as it documents.
    if (await page.evaluate(() => document.activeElement?.classList.contains('cm-content'))) await page.keyboard.press('Escape');
    await page.keyboard.press('Tab');
    const at = await page.evaluate(() => {
      const e = document.activeElement;
      return e instanceof HTMLElement && e.dataset.keyboardTest !== undefined
        ? { id: Number(e.dataset.keyboardTest), now: Number(e.getAttribute('aria-valuenow')), max: Number(e.getAttribute('aria-valuemax')) }
        : null;
    });
    if (!at || moved.has(at.id)) continue;
    const key = at.now < at.max ? 'ArrowRight' : 'ArrowLeft';
    await page.keyboard.press(key);
    const after = await page.evaluate(() => Number(document.activeElement.getAttribute('aria-valuenow')));
    moved.set(at.id, { key, before: at.now, after });
  }
  const notReached = sliders.filter((_, i) => !moved.has(i));
  expect(notReached, 'sliders Tab never reached').toEqual([]);
  const stuck = [...moved].filter(([, m]) => (m.key === 'ArrowRight' ? !(m.after > m.before) : !(m.after < m.before)));
  expect(stuck.map(([i, m]) => `${sliders[i]}: ${m.key} ${m.before} -> ${m.after}`), 'sliders the arrow keys did not move').toEqual([]);
}

describe.each(TARGETS)('$name', ({ path, ready, demo: isDemo = false }) => {
  it(`no WCAG 2.1 A/AA violation (axe-core) in English and Chinese${isDemo ? '; sliders work from the keyboard' : ''}`, async () => {
    const { page, problems, close } = await open(path, 'en', ready);
    expect(await axe(page), 'en').toEqual([]);
    await page.click('button.lang');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await axe(page), 'zh').toEqual([]);
    if (isDemo) await keyboardOnly(page);
    expect(problems).toEqual([]);
    await close();
  });
});
