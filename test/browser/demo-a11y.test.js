// Page accessibility that the demo frame provides to every page: the pose in words for
// screen readers, colour never the only signal, and prefers-reduced-motion (nothing moves
// by itself until the reader presses play). Contrast is checked by the axe-core test.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { openPage, browserName, frames } from './setup/page.js';

const DEG = Math.PI / 180;
const ready = () => window.demo && window.demo.ready;

// docs/lesson.md#yxz-matrix, typed in: R = Ry(a)·Rx(b)·Rz(g), row-major.
function lessonR(a, b, g) {
  const [c1, s1, c2, s2, c3, s3] = [Math.cos(a), Math.sin(a), Math.cos(b), Math.sin(b), Math.cos(g), Math.sin(g)];
  return [
    [c1 * c3 + s1 * s2 * s3, c3 * s1 * s2 - c1 * s3, c2 * s1],
    [c2 * s3, c2 * c3, -s2],
    [c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * c3 * s2, c1 * c2],
  ];
}

/**
 * The expected words, from the closed form: the nose is R·ẑ (third column), the left wing
 * R·x̂ (first column). Heading from the nose's horizontal part (positive towards +x, the
 * airplane's left), elevation from its height; the bank is the wing's height above the
 * level line, measured in the plane across the nose.
 */
function expectedWords({ alpha, beta, gamma }) {
  const R = lessonR(alpha * DEG, beta * DEG, gamma * DEG);
  const nose = [R[0][2], R[1][2], R[2][2]];
  const wing = [R[0][0], R[1][0], R[2][0]];
  const heading = Math.round(Math.atan2(nose[0], nose[2]) / DEG);
  const elevation = Math.round(Math.asin(nose[1]) / DEG);
  // level line = ŷ × nose = (nz, 0, -nx) / |…|; across = nose × level
  const l = Math.hypot(nose[2], nose[0]);
  const level = [nose[2] / l, 0, -nose[0] / l];
  const across = [nose[1] * level[2] - nose[2] * level[1], nose[2] * level[0] - nose[0] * level[2], nose[0] * level[1] - nose[1] * level[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const bank = Math.round(Math.atan2(dot(wing, across), dot(wing, level)) / DEG);
  const en = [
    heading === 0 ? 'straight ahead' : `${Math.abs(heading)}° ${heading > 0 ? 'left' : 'right'}`,
    elevation === 0 ? 'level' : `${Math.abs(elevation)}° ${elevation > 0 ? 'up' : 'down'}`,
    bank === 0 ? 'wings level' : `left wing ${Math.abs(bank)}° ${bank > 0 ? 'up' : 'down'}`,
  ];
  const zh = [
    heading === 0 ? '朝正前方' : `向${heading > 0 ? '左' : '右'} ${Math.abs(heading)}°`,
    elevation === 0 ? '水平' : `向${elevation > 0 ? '上' : '下'} ${Math.abs(elevation)}°`,
    bank === 0 ? '机翼水平' : `左翼${bank > 0 ? '抬起' : '下沉'} ${Math.abs(bank)}°`,
  ];
  return { en: `nose ${en[0]} and ${en[1]}, ${en[2]}`, zh: `机头${zh[0]}、${zh[1]}，${zh[2]}` };
}

async function poseText(page) {
  return page.$eval('.pose-text', (n) => n.textContent);
}

/** Sets a pose and waits until the live region has settled on `want`. */
async function setAndWait(page, pose, want) {
  const before = await page.evaluate((p) => {
    window.demo.set(p);
    // Read in the same task: the region is written only after the changes settle.
    return document.querySelector('.pose-text').textContent;
  }, pose);
  await page.waitForFunction((w) => document.querySelector('.pose-text').textContent === w, { timeout: 20_000 }, want).catch(() => {});
  return { before, after: await poseText(page) };
}

describe('the pose in words (aria-live)', () => {
  let h;
  beforeAll(async () => {
    h = await openPage('/examples/euler/index.html', { width: 1000, height: 640, waitFor: ready });
    await h.page.evaluate(() => window.demo.ready);
    // A fresh browser context and an English browser: the page starts in English.
    expect(await h.page.evaluate(() => document.documentElement.lang)).toBe('en');
  });
  afterAll(() => h?.close());

  it('is a polite live region', async () => {
    const attrs = await h.page.$eval('.pose-text', (n) => ({ live: n.getAttribute('aria-live'), shown: n.getBoundingClientRect().width }));
    expect(attrs.live).toBe('polite');
    expect(attrs.shown).toBeLessThanOrEqual(1); // visually hidden, read by screen readers
  });

  it('says where the nose points and how the wings are banked, after the changes settle', async () => {
    const poses = [
      { alpha: 0, beta: 0, gamma: 0 },
      { alpha: 30, beta: -20, gamma: 0 },
      { alpha: -45, beta: 10, gamma: 25 },
      { alpha: 120, beta: -35, gamma: -60 },
      { alpha: -170, beta: 50, gamma: 170 },
    ];
    let previous = null;
    for (const pose of poses) {
      const want = expectedWords(pose).en;
      const { before, after } = await setAndWait(h.page, { ...pose, order: 'YXZ' }, want);
      expect(after, JSON.stringify(pose)).toBe(want);
      // Not rewritten within the task of the change (throttled, never on every step).
      if (previous !== null && previous !== want) expect(before).toBe(previous);
      previous = want;
    }
    expect(expectedWords({ alpha: 30, beta: -20, gamma: 0 }).en).toBe('nose 30° left and 20° up, wings level');
    expect(h.problems).toEqual([]);
  });

  it('speaks Chinese after the language toggle', async () => {
    const pose = { alpha: -45, beta: 10, gamma: 25 };
    await setAndWait(h.page, pose, expectedWords(pose).en);
    await h.page.click('.lang');
    await h.page.waitForFunction((w) => document.querySelector('.pose-text').textContent === w, { timeout: 20_000 }, expectedWords(pose).zh).catch(() => {});
    expect(await poseText(h.page)).toBe(expectedWords(pose).zh);
    await h.page.click('.lang');
  });
});

describe('colour is never the only signal', () => {
  let h;
  beforeAll(async () => {
    h = await openPage('/examples/interpolation/index.html', { width: 1100, height: 700, waitFor: ready });
    await h.page.evaluate(() => window.demo.ready);
  });
  afterAll(() => h?.close());

  it('the three interpolation curves differ by line style in the legend and on the labels', async () => {
    const styles = await h.page.evaluate(() =>
      [...document.querySelectorAll('.interp-legend .swatch, .interp-label')].map((n) => [n.className, n.dataset.method, getComputedStyle(n)[n.classList.contains('swatch') ? 'borderTopStyle' : 'borderBottomStyle']]),
    );
    const byMethod = (cls) => Object.fromEntries(styles.filter(([c]) => c.includes(cls)).map(([, m, s]) => [m, s]));
    for (const cls of ['swatch', 'interp-label']) {
      expect(byMethod(cls)).toEqual({ euler: 'solid', nlerp: 'dashed', slerp: 'dotted' });
    }
  });

  it('the axes helper is labelled x, y, z on the picture', async () => {
    const labels = await h.page.$$eval('.axis-label', (ls) => ls.map((l) => ({ text: l.textContent, hidden: l.hidden })));
    expect(labels.map((l) => l.text)).toEqual(['x', 'y', 'z']);
    expect(labels.some((l) => !l.hidden)).toBe(true);
    await h.page.evaluate(() => window.demo.set({ axes: false }));
    expect(await h.page.$$eval('.axis-label', (ls) => ls.every((l) => l.hidden))).toBe(true);
    await h.page.evaluate(() => window.demo.set({ axes: true }));
  });

  it('an ok or warn status carries a mark (✓ / ⚠), not only its colour', async () => {
    const p = await openPage('/examples/euler/index.html', { width: 1000, height: 640, waitFor: ready });
    await p.page.evaluate(() => window.demo.ready);
    const read = () => p.page.$eval('[data-readout="lock"] .value', (n) => ({ cls: n.className, mark: n.querySelector('.status-mark')?.textContent ?? '' }));
    await p.page.evaluate(() => window.demo.set({ order: 'YXZ', beta: 20 }));
    const free = await read();
    await p.page.evaluate(() => window.demo.set({ beta: 90 }));
    const locked = await read();
    expect(free).toEqual({ cls: 'value ok', mark: '✓ ' });
    expect(locked).toEqual({ cls: 'value warn', mark: '⚠ ' });
    expect(p.problems).toEqual([]);
    await p.close();
  });
});

/** Opens a page in English with prefers-reduced-motion: reduce, emulated before its scripts run. */
async function openReduced(path) {
  const h = await openPage(path, {
    width: 1000,
    height: 640,
    lang: 'en',
    beforeLoad: (page) => page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]),
    waitFor: ready,
    waitTimeout: 60_000,
  });
  await h.page.evaluate(() => window.demo.ready);
  return h;
}

// Chromium only: puppeteer emulates prefers-reduced-motion through CDP, which WebDriver BiDi
// (Firefox) does not offer; vitest lists these as skipped in the Firefox project.
describe.runIf(browserName() !== 'firefox')('prefers-reduced-motion (Chromium: emulated through CDP)', () => {
  it('the spinning top starts paused, says why, and plays from the keyboard', async () => {
    const h = await openReduced('/examples/spinning-top/index.html');
    const first = await h.page.evaluate(() => ({ ...window.demo.state, button: document.querySelector('[data-action="play"]').textContent }));
    expect(first.playing).toBe(false);
    expect(first.button).toMatch(/paused: your system asks for reduced motion/);
    await frames(h.page);
    expect(await h.page.evaluate(() => window.demo.state.time)).toBe(first.time);
    await h.page.focus('[data-action="play"]');
    await h.page.keyboard.press('Enter');
    const playing = await h.page.evaluate(() => ({ ...window.demo.state, button: document.querySelector('[data-action="play"]').textContent }));
    expect(playing.playing).toBe(true);
    expect(playing.button).toMatch(/pause/);
    expect(playing.button).not.toMatch(/reduced motion/);
    await h.page.waitForFunction((t0) => window.demo.state.time > t0, { timeout: 20_000 }, first.time);
    // Paused again by the reader: the plain label, the hold is over.
    await h.page.keyboard.press('Enter');
    expect(await h.page.$eval('[data-action="play"]', (b) => b.textContent)).toBe('▶ play');
    expect(h.problems).toEqual([]);
    await h.close();
  });

  it('a shared link that plays the interpolation starts paused, in Chinese too', async () => {
    const h = await openReduced('/examples/interpolation/index.html#t=0.2&playing=true');
    const s = await h.page.evaluate(() => ({ ...window.demo.state, button: document.querySelector('[data-action="play"]').textContent }));
    expect(s.playing).toBe(false);
    expect(s.t).toBe(0.2);
    expect(s.button).toMatch(/reduced motion/);
    await frames(h.page);
    expect(await h.page.evaluate(() => window.demo.state.t)).toBe(0.2);
    await h.page.click('.lang');
    expect(await h.page.$eval('[data-action="play"]', (b) => b.textContent)).toMatch(/系统要求减少动态效果/);
    expect(h.problems).toEqual([]);
    await h.close();
  });

  it('without the preference the spinning top plays by itself', async () => {
    const h = await openPage('/examples/spinning-top/index.html', { width: 1000, height: 640, waitFor: ready });
    await h.page.evaluate(() => window.demo.ready);
    expect(await h.page.evaluate(() => window.demo.state.playing)).toBe(true);
    await h.close();
  });
});

describe('the axis letters stay on the picture', () => {
  // At 1280×860 the Euler page's x axis runs off the picture's right edge under the panel;
  // its letter goes where the axis crosses the edge.
  it.each([
    [1280, 860],
    [1600, 1000],
  ])('on the Euler page at %i×%i every shown letter is inside the picture', async (width, height) => {
    const h = await openPage('/examples/euler/index.html', { width, height, waitFor: ready });
    try {
      await h.page.evaluate(() => window.demo.ready);
      await frames(h.page, 3);
      const boxes = await h.page.$$eval('.axis-label', (ls) =>
        ls.map((l) => {
          const r = l.getBoundingClientRect();
          const s = l.parentElement.getBoundingClientRect();
          return { name: l.textContent, hidden: l.hidden, inside: r.left >= s.left && r.right <= s.right && r.top >= s.top && r.bottom <= s.bottom };
        }),
      );
      expect(boxes.filter((b) => !b.hidden).length).toBeGreaterThan(0);
      for (const b of boxes) if (!b.hidden) expect(b, b.name).toMatchObject({ inside: true });
    } finally {
      await h.close();
    }
  });
});
