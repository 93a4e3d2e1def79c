// Pixel helpers for the browser tests: screenshots as PNG objects, and comparisons.
import { PNG } from 'pngjs';
import pixelmatch from 'pixelmatch';

/**
 * Screenshot of one element (default: the demo canvas) as a decoded PNG.
 * @param {import('puppeteer').Page} page
 */
export async function shot(page, selector = 'canvas') {
  const handle = await page.$(selector);
  if (!handle) throw new Error(`shot: no element matches ${selector}`);
  const buf = await handle.screenshot();
  return PNG.sync.read(Buffer.from(buf));
}

/** Fraction of pixels that pixelmatch (default threshold) calls different. */
export function diffRatio(a, b) {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`diffRatio: sizes differ ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  return pixelmatch(a.data, b.data, null, a.width, a.height) / (a.width * a.height);
}

/** Fraction of pixels farther than `tol` (per channel) from the most common colour. */
export function coverage(png, tol = 12) {
  const counts = new Map();
  const d = png.data;
  for (let i = 0; i < d.length; i += 4 * 7) {
    const key = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  let bg = 0;
  let best = -1;
  for (const [k, n] of counts) if (n > best) (best = n), (bg = k);
  const br = bg >> 16, bgG = (bg >> 8) & 255, bb = bg & 255;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - br) > tol || Math.abs(d[i + 1] - bgG) > tol || Math.abs(d[i + 2] - bb) > tol) n++;
  }
  return n / (png.width * png.height);
}
