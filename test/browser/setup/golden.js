// Golden screenshots: each demo page's picture at a few states, committed under
// test/browser/golden/ and compared with a tolerance. The pages use the site's own fonts
// (assets/fonts/), so the pictures and the canvas sizes do not depend on the machine's fonts:
// these pass the same on a machine with only the DejaVu and Liberation fonts as with many.
// every-page.js takes them on the fresh page it opens from a link (GOLDEN_VIEW). To re-take
// them after an intended change of the pictures:
//   UPDATE_GOLDEN=1 npx vitest run --project browser -t "golden pictures"
// Chromium only: Firefox (the `firefox` project) rasterises lines and text differently, so
// its pictures are checked against the math in the demo-*.test.js files instead.
import { expect } from 'vitest';
import { existsSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { PNG } from 'pngjs';
import { shot, diffRatio } from './pixels.js';

const dir = new URL('../golden/', import.meta.url);
const update = process.env.UPDATE_GOLDEN === '1';
const TOLERANCE = 0.01; // fraction of pixels pixelmatch may call different

/** The viewport the golden pictures were taken at (CSS pixels, device pixel ratio 1). */
export const GOLDEN_VIEW = { width: 1100, height: 620 };

// States that do not move by themselves (animated pages are paused at a given time).
export const GOLDEN_STATES = {
  affine: [{}, { tx: 1.5, alpha: 30, beta: -15, sx: 1.4 }, { composition: 'RTS', tx: 2, alpha: 45 }],
  euler: [{}, { alpha: 30, beta: 20, gamma: 10 }, { alpha: 40, beta: 90, gamma: -20, order: 'YXZ' }],
  'gimbal-lock': [{}, { alpha: 25, beta: 60, gamma: 20 }, { alpha: 0, beta: 90, gamma: 0 }],
  'axis-angle': [{}, { x: 0, y: 1, z: 0, alpha: 90 }, { x: 1, y: 2, z: 3, alpha: -150 }],
  'spinning-top': [{ time: 0 }, { time: 0.4 }, { time: 2.5, tilt: 35 }],
  interpolation: [{ t: 0, playing: false }, { t: 0.5, playing: false }, { keys: '4', t: 0.4, playing: false }],
  conversions: [{}, { alpha: 30, beta: 20, gamma: 10 }],
  'look-at': [{}, { tx: 0, ty: 0.1, tz: -5 }, { tx: -4, ty: 3, tz: -2, method: 'lookRotation' }],
  'double-cover': [{ alpha: 300, playing: false }, { x: 0, y: 1, z: 1, alpha: 360, relaxed: true }, { alpha: 720 }],
  'exp-map': [{}, { vx: 0, vy: 0, vz: 0, wx: 0, wy: 1, wz: 0, time: 10 }],
  'swing-twist': [{}, { alpha: 60, beta: 40, gamma: 0, twistAxis: 'z' }, { alpha: 30, beta: -20, gamma: 120, twistAxis: 'z', limit: true }],
  challenges: [{}, { level: '2', target: 3, alpha: 50, beta: 90, gamma: 20 }, { level: '3', target: 1, axisX: 1, axisY: 1, axisZ: 0, angle: 45 }],
};

/**
 * From the demo's defaults, each state of GOLDEN_STATES[name] in turn: the canvas equals its
 * committed picture (or, with UPDATE_GOLDEN=1, is written as it). The page is at GOLDEN_VIEW,
 * in English, with a camera nothing has moved.
 * @param {import('puppeteer').Page} page
 * @param {string} name
 */
export async function expectGolden(page, name) {
  await page.evaluate(() => {
    const d = {};
    for (const [k, s] of Object.entries(window.demo.schema)) if (!s.readonly) d[k] = s.default;
    window.demo.set(d);
  });
  await page.mouse.move(GOLDEN_VIEW.width - 1, GOLDEN_VIEW.height - 1); // keep the pointer off the canvas
  mkdirSync(dir, { recursive: true });
  const missing = [];
  for (const [i, state] of GOLDEN_STATES[name].entries()) {
    await page.evaluate((s) => window.demo.set(s), state);
    const png = await shot(page);
    const file = new URL(`${name}-${i}.png`, dir);
    if (update) {
      writeFileSync(file, PNG.sync.write(png));
      continue;
    }
    if (!existsSync(file)) {
      missing.push(file.pathname);
      continue;
    }
    const golden = PNG.sync.read(readFileSync(file));
    expect([png.width, png.height], `${name}-${i} size`).toEqual([golden.width, golden.height]);
    expect(diffRatio(png, golden), `${name}-${i} ${JSON.stringify(state)}`).toBeLessThanOrEqual(TOLERANCE);
  }
  expect(missing, 'golden files missing: re-take them with UPDATE_GOLDEN=1').toEqual([]);
}
