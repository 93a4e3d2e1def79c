// The site on a phone held upright (390×844 CSS pixels), in English and in Chinese: the
// headers give the title a line of its own (it was once squeezed into a column of four
// characters between the notes link and the language button), nothing is cut off or wider
// than the screen. Measured from the boxes the browser lays out, as ratios and line counts,
// so the checks hold with whatever fonts the machine draws with.
import { describe, it, expect, afterAll } from 'vitest';
import { openPage } from './setup/page.js';

const PHONE = { width: 390, height: 844 };
const TARGETS = [
  { name: 'the gallery', path: '/examples/index.html', ready: () => document.querySelector('.card h2')?.textContent },
  { name: 'the notes', path: '/examples/notes/index.html', ready: () => document.querySelector('h1')?.textContent },
  // The longest titles of the demo pages.
  { name: 'phone', path: '/examples/phone/index.html', ready: () => window.demo && window.demo.ready },
  { name: 'look-at', path: '/examples/look-at/index.html', ready: () => window.demo && window.demo.ready },
];

/** Runs in the page: what a reader of a small screen would stumble on. */
function measure() {
  const header = document.querySelector('header');
  const h1 = header.querySelector('h1');
  /** Lines of an element's text: the distinct tops of its text's boxes. */
  const lines = (e) => {
    const range = document.createRange();
    range.selectNodeContents(e);
    return new Set([...range.getClientRects()].filter((r) => r.width > 0).map((r) => Math.round(r.top))).size;
  };
  const style = getComputedStyle(header);
  const inner = header.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
  const box = h1.getBoundingClientRect();
  return {
    title: h1.textContent,
    titleShare: box.width / inner,
    titleWiderThanTall: box.width > box.height,
    titleLines: lines(h1),
    // A button on one line (a word per line was the old "中" over "文"); a link on at most two.
    controlLines: [...header.querySelectorAll('a, button')]
      .filter((e) => e.getClientRects().length)
      .map((e) => [e.textContent, lines(e), e.tagName === 'BUTTON' ? 1 : 2])
      .filter(([, n, most]) => n > most),
    headerCut: header.scrollHeight > header.clientHeight + 1 || header.scrollWidth > header.clientWidth + 1,
    outside: [...header.children].filter((e) => e.getClientRects().length && e.getBoundingClientRect().right > innerWidth + 0.5).map((e) => e.textContent),
    scrollWidth: document.documentElement.scrollWidth,
  };
}

describe.each(TARGETS)('$name at 390×844', ({ path, ready }) => {
  const handles = [];
  afterAll(() => Promise.all(handles.map((h) => h.close())));

  it('the title has a line of its own, at most two lines long; nothing is cut off or wider than the screen (English, Chinese)', async () => {
    const h = await openPage(path, { ...PHONE, lang: 'en', waitFor: ready });
    handles.push(h);
    await h.page.evaluate(() => (window.demo ? window.demo.ready : null));
    for (const lang of ['en', 'zh']) {
      if (lang === 'zh') await h.page.click('button.lang');
      await h.page.evaluate(() => document.fonts.ready.then(() => true));
      expect(await h.page.evaluate(() => document.documentElement.lang)).toBe(lang === 'zh' ? 'zh-CN' : 'en');
      const m = await h.page.evaluate(measure);
      const where = `${lang}: ${m.title}`;
      expect(m.titleShare, where).toBeGreaterThan(0.9);
      expect(m.titleWiderThanTall, where).toBe(true);
      expect(m.titleLines, where).toBeLessThanOrEqual(2);
      expect(m.controlLines, `${where}: buttons on one line, links on at most two`).toEqual([]);
      expect(m.headerCut, where).toBe(false);
      expect(m.outside, where).toEqual([]);
      expect(m.scrollWidth, `${where}: no sideways scrolling`).toBeLessThanOrEqual(PHONE.width);
    }
    expect(h.problems).toEqual([]);
  });
});
