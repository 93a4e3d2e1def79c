// The benchmark is only fair if every library's scene does the same work: this draws one
// frame of each bench page (bench/pages, N = 100 full airplanes) and checks that gyrogl, OGL,
// three.js, the raw WebGL loop and the three instanced scenes all draw the same picture, with
// the expected number of draw calls and no GL error. The raw loop is the oracle: its model
// matrices are written in closed form (docs/lesson.md#elementary-rotations) in
// bench/pages/scene-raw.js. The raw picture is drawn once before the tests (beforeAll), so
// each test stands alone and any one can run by itself (-t).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { PNG } from 'pngjs';
import { openPage } from './setup/page.js';
import { diffRatio, coverage } from './setup/pixels.js';

const N = 100;
const T = 1.7; // seconds of scene time: every airplane turned by a different angle
const open = [];
afterAll(async () => {
  for (const h of open) await h.close();
});

/** Loads a bench page and draws frame T; returns its picture and the draw calls it made. */
async function draw(query) {
  const handle = await openPage(`/bench/pages/render.html?${query}&count=1`, { width: 400, height: 300 });
  open.push(handle);
  const { page, problems } = handle;
  await page.waitForFunction(() => window.benchReady || window.benchError);
  const failed = await page.evaluate(() => window.benchError || null);
  expect(failed, query).toBe(null);
  const check = await page.evaluate((t) => window.bench.check(t), T);
  const px = await page.evaluate((t) => window.bench.pixels(t), T);
  expect(problems, query).toEqual([]);
  const png = new PNG({ width: px.width, height: px.height });
  Buffer.from(px.data, 'base64').copy(png.data);
  return { png, draws: check.draws, error: px.error };
}

describe('bench pages draw the same scene', () => {
  let raw;
  beforeAll(async () => {
    raw = await draw(`lib=raw&n=${N}`);
  });

  it('the raw loop draws N airplanes in N draw calls', () => {
    expect(raw.draws).toBe(N);
    expect(raw.error).toBe(0);
    // airplanes cover a fair share of the picture, and not all of it
    const c = coverage(raw.png);
    expect(c).toBeGreaterThan(0.05);
    expect(c).toBeLessThan(0.9);
  });

  for (const [query, draws] of [
    [`lib=gyrogl&n=${N}`, N],
    [`lib=ogl&n=${N}`, N],
    [`lib=three&n=${N}`, N],
    [`lib=gyrogl&n=${N}&mode=instanced`, 1],
    [`lib=ogl&n=${N}&mode=instanced`, 1],
    [`lib=three&n=${N}&mode=instanced`, 1],
  ]) {
    it(`${query}: ${draws} draw call(s), the raw loop's picture`, async () => {
      const r = await draw(query);
      expect(r.draws).toBe(draws);
      expect(r.error).toBe(0);
      expect(diffRatio(r.png, raw.png)).toBeLessThan(0.01);
    });
  }
});
