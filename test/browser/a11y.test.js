// Accessibility of the pages that are not demos (the gallery and every other
// examples/<name>/index.html, such as the Notes page, so a new page is checked as soon as it
// exists), in English and in Chinese: axe-core (setup/axe.js) finds no violation of the WCAG
// 2.1 A and AA rules. The demo pages of examples/common/pages.js get the same check, and the
// keyboard-only walk over their sliders, in their own files (setup/every-page.js).
import { describe, it, expect } from 'vitest';
import { readdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PAGES } from '../../examples/common/pages.js';
import { openPage } from './setup/page.js';
import { axe } from './setup/axe.js';

const EXAMPLES = fileURLToPath(new URL('../../examples/', import.meta.url));
const others = readdirSync(EXAMPLES)
  .filter((n) => existsSync(join(EXAMPLES, n, 'index.html')) && !PAGES.some((p) => p.name === n))
  .map((n) => ({ name: n, path: `/examples/${n}/index.html`, ready: () => document.querySelector('h1')?.textContent }));
const TARGETS = [
  { name: 'the gallery', path: '/examples/index.html', ready: () => document.querySelector('.card h2')?.textContent },
  ...others,
];

async function open(path, lang, ready) {
  const handle = await openPage(path, { width: 1100, height: 800, lang, waitFor: ready });
  await handle.page.evaluate(() => (window.demo ? window.demo.ready : null));
  await handle.page.evaluate(() => document.fonts.ready.then(() => true));
  return handle;
}

describe.each(TARGETS)('$name', ({ path, ready }) => {
  it('no WCAG 2.1 A/AA violation (axe-core) in English and Chinese', async () => {
    const { page, problems, close } = await open(path, 'en', ready);
    expect(await axe(page), 'en').toEqual([]);
    await page.click('button.lang');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await axe(page), 'zh').toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });
});
