// The fonts a page draws its text with, from Chromium's own account over DevTools: every
// piece of text in a shipped web font (assets/fonts/, examples/common/fonts.css), never a
// system one, so the layout and the golden pictures do not depend on the machine's fonts.
// fonts.test.js runs it on the gallery and the Notes; every-page.js on each demo page.
import { expect } from 'vitest';

/**
 * Every font Chromium used to draw the text of the page, as "family (web|system)" with a few
 * of the elements drawn with it, from DevTools' CSS.getPlatformFontsForNode on each element
 * with text of its own. KaTeX's MathML copy of each formula is left out: it is for screen
 * readers, clipped to nothing on screen.
 */
async function fontsUsed(page) {
  await page.evaluate(() => {
    for (const e of document.body.querySelectorAll('*')) {
      if (e.closest('.katex-mathml')) continue;
      if ([...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent.trim())) e.dataset.fontCheck = '';
    }
  });
  const cdp = await page.createCDPSession();
  await cdp.send('DOM.enable');
  await cdp.send('CSS.enable');
  const { root } = await cdp.send('DOM.getDocument', { depth: -1 });
  const { nodeIds } = await cdp.send('DOM.querySelectorAll', { nodeId: root.nodeId, selector: '[data-font-check]' });
  const answers = await Promise.all(
    nodeIds.map(async (nodeId) => {
      const { fonts } = await cdp.send('CSS.getPlatformFontsForNode', { nodeId });
      const { node } = await cdp.send('DOM.describeNode', { nodeId });
      const attrs = node.attributes ?? [];
      const cls = attrs.includes('class') ? `.${attrs[attrs.indexOf('class') + 1]}` : '';
      return { fonts, where: `${node.localName}${cls}` };
    }),
  );
  await cdp.detach();
  const used = new Map();
  for (const { fonts, where } of answers) {
    for (const f of fonts) {
      const key = `${f.familyName} (${f.isCustomFont ? 'web' : 'system'})`;
      if (!used.has(key)) used.set(key, []);
      if (used.get(key).length < 3) used.get(key).push(where);
    }
  }
  expect(nodeIds.length, 'elements with text').toBeGreaterThan(5);
  return used;
}

const SHIPPED = ['Noto Sans CJK SC', 'DejaVu Sans', 'DejaVu Sans Mono'];

/**
 * In English, then in Chinese (after the page's language button): every element's text is
 * drawn with a shipped web font (KaTeX's own web fonts aside), the Chinese face among them,
 * and the header names our family first. Leaves the page in Chinese.
 * @param {import('puppeteer').Page} page  open in English
 */
export async function expectShippedFonts(page) {
  for (const lang of ['en', 'zh']) {
    if (lang === 'zh') await page.click('button.lang');
    await page.evaluate(() => document.fonts.ready.then(() => true));
    expect(await page.evaluate(() => document.documentElement.lang)).toBe(lang === 'zh' ? 'zh-CN' : 'en');
    const used = await fontsUsed(page);
    const system = [...used].filter(([key]) => key.endsWith('(system)'));
    expect(system, `${lang}: text drawn with a system font`).toEqual([]);
    // KaTeX's own fonts are web fonts too; everything else is one of ours.
    const others = [...used.keys()].filter((key) => !SHIPPED.some((f) => key === `${f} (web)`) && !/^KaTeX_/.test(key));
    expect(others, lang).toEqual([]);
    expect(used.has('Noto Sans CJK SC (web)'), lang).toBe(true);
  }
  // The header's font by name: the computed style starts with our family, which has loaded.
  expect(await page.$eval('h1', (h) => getComputedStyle(h).fontFamily)).toMatch(/^["']?gyrogl Sans["']?,/);
  expect(await page.evaluate(() => document.fonts.check('16px "gyrogl Sans"', '欧拉角 Euler'))).toBe(true);
}
