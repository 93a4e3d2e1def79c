// Accessibility checks shared by the browser tests: axe-core's WCAG 2.1 A and AA rules
// (node_modules/axe-core, evaluated by the test driver so the page's CSP is not involved), and
// a keyboard-only walk that Tabs to every enabled, shown slider and moves it with an arrow key.
import { expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

/** One readable line per failing node: rule, impact, what it wants, where, and why it failed. */
function describeViolations(violations) {
  return violations.flatMap((v) =>
    v.nodes.map((n) => `${v.id} (${v.impact}): ${v.help} | ${n.target.join(' ')} | ${n.failureSummary.replace(/\s+/g, ' ')}`),
  );
}

/** Runs axe-core's WCAG 2.1 A/AA rules on the page as it is; returns one line per failing node. */
export async function axe(page) {
  // Evaluated by the test driver, not added as a <script>, so the page's CSP is not involved.
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(`${AXE};true`);
  const result = await page.evaluate(
    (tags) => window.axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] }),
    TAGS,
  );
  return describeViolations(result.violations);
}

/** Tabs through the page; every enabled slider must be reached and move with an arrow key. */
export async function keyboardOnly(page) {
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
