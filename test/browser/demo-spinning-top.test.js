// The spinning-top page (docs/lesson.md#spinning-top): the pose is M(t) = Ry(ωp·t)·Rx(θ)·Ry(ωs·t),
// a pure function of the simulated time, so 30 and 60 frames per second draw the same
// picture at the same time. The oracle is the lesson's elementary rotations (§2), here.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openPage, frames, until, selectAll } from './setup/page.js';
import { openDemo } from './setup/demo.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { Rx, Ry, apply, mul, quatMatrix } from '../oracles.js';

const DEG = Math.PI / 180;
const PAGE = '/examples/spinning-top/index.html';
const ready = () => window.demo && window.demo.ready;

// ---- the oracle: row-major 3×3 rotations and products (test/oracles.js) ----
const model = ({ spin, precession, tilt, time }) => mul(mul(Ry(precession * time * DEG), Rx(tilt * DEG)), Ry(spin * time * DEG));
const axisOf = ({ precession, tilt, time }) => apply(mul(Ry(precession * time * DEG), Rx(tilt * DEG)), [0, 1, 0]);

/** Largest difference between a row-major 3×3 rotation (pivot at the origin) and a column-major 4×4. */
function maxDiff(r, m) {
  let d = 0;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) d = Math.max(d, Math.abs(r[i][j] - m[j * 4 + i]));
  // No translation: the tip stays at the origin.
  for (const k of [3, 7, 11, 12, 13, 14]) d = Math.max(d, Math.abs(m[k]));
  return Math.max(d, Math.abs(m[15] - 1));
}

function rng(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

let page, problems, close;
const set = (partial) => page.evaluate((p) => window.demo.set(p), partial);
const state = () => page.evaluate(() => ({ ...window.demo.state }));
const matrix = () => page.evaluate(() => Array.from(window.demo.mesh.worldMatrix));

beforeAll(async () => {
  ({ page, problems, close } = await openPage(PAGE + '#playing=false', { width: 800, height: 600, waitFor: ready }));
  expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
});
afterAll(async () => {
  await close();
});

describe('spinning-top page', () => {
  it('draws the top paused at t = 0 when the link says playing=false', async () => {
    const s = await state();
    expect(s).toMatchObject({ spin: 720, precession: 60, tilt: 20, playing: false, time: 0 });
    expect(maxDiff(model(s), await matrix())).toBeLessThan(1e-12);
    expect(coverage(await shot(page))).toBeGreaterThan(0.02);
    expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
    expect(await page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(0);
    expect(problems).toEqual([]);
  });

  it('has M = Ry(ωp·t)·Rx(θ)·Ry(ωs·t) and the body axis Ry(ωp·t)·Rx(θ)·(0,1,0), unit length, for random parameters', async () => {
    const r = rng(8_2024);
    for (let i = 0; i < 10; i++) {
      const p = {
        spin: Math.round(r() * 2880 - 1440),
        precession: Math.round(r() * 720 - 360),
        tilt: Math.round(r() * 60),
        time: Math.round(r() * 2000) / 100,
      };
      const s = await set(p);
      expect(s.playing).toBe(false); // setting the time pauses
      expect(maxDiff(model(s), await matrix()), JSON.stringify(p)).toBeLessThan(1e-12);
      const axis = await page.evaluate(() => window.demo.axis);
      const oracle = axisOf(s);
      for (let k = 0; k < 3; k++) expect(Math.abs(axis[k] - oracle[k])).toBeLessThan(1e-12);
      expect(Math.abs(Math.hypot(...axis) - 1)).toBeLessThan(1e-12);
      // The spin drops out of the axis, the precession does not.
      expect(oracle[1]).toBeCloseTo(Math.cos(p.tilt * DEG), 12);
      // The quaternion readout (3 decimals) is the same rotation (docs/lesson.md#quaternion-matrix).
      const q = await page.$eval('[data-readout="quaternion"] .vector', (n) => n.textContent.match(/-?\d+\.\d+/g).map(Number));
      const Rq = quatMatrix(q);
      const Ro = model(s);
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) expect(Math.abs(Rq[a][b] - Ro[a][b])).toBeLessThan(1e-2);
      const lengthText = await page.$eval('[data-readout="axis-length"] .value', (n) => n.textContent);
      expect(lengthText).toBe('1.000000000000');
      const shown = await page.$eval('[data-readout="axis"] .vector', (n) => n.textContent.match(/-?\d+\.\d+/g).map(Number));
      shown.forEach((v, k) => expect(Math.abs(v - oracle[k])).toBeLessThan(6e-4));
    }
    expect(problems).toEqual([]);
  });

  it('draws the same picture at the same simulated time at 30 and at 60 frames per second', async () => {
    await set({ spin: 500, precession: 90, tilt: 30, time: 0 });
    const s30 = await page.evaluate(() => window.demo.runFrames(39, 1 / 30)); // 1.3 s
    const at30 = await shot(page);
    const m30 = await matrix();
    await set({ time: 0 });
    const s60 = await page.evaluate(() => window.demo.runFrames(78, 1 / 60)); // 1.3 s
    const at60 = await shot(page);
    const m60 = await matrix();
    expect(s30.time).toBeCloseTo(1.3, 9);
    expect(s60.time).toBeCloseTo(1.3, 9);
    expect(s30.playing).toBe(false);
    expect(maxDiff(model({ ...s30, time: 1.3 }), m30)).toBeLessThan(1e-9);
    expect(maxDiff(model({ ...s60, time: 1.3 }), m60)).toBeLessThan(1e-9);
    expect(diffRatio(at30, at60)).toBeLessThanOrEqual(0.005);
    // ... and the same as jumping straight to t = 1.3.
    await set({ time: 1.3 });
    expect(diffRatio(at30, await shot(page))).toBeLessThanOrEqual(0.005);
    // The comparison can fail: a twentieth of a second later the picture is different.
    await set({ time: 1.35 });
    expect(diffRatio(at30, await shot(page))).toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
  });

  it('plays and pauses with the real buttons and the keyboard; step adds 1/30 s', async () => {
    await set({ spin: 720, precession: 60, tilt: 20, time: 0.5 });
    const paused = await shot(page);
    await page.click('button[data-action="play"]');
    expect((await state()).playing).toBe(true);
    expect(await page.$eval('button[data-action="play"]', (b) => b.textContent)).toMatch(/pause/i);
    await until(page, () => window.demo.state.time > 0.55);
    const t1 = (await state()).time;
    expect(t1).toBeGreaterThan(0.55);
    expect(diffRatio(paused, await shot(page))).toBeGreaterThan(0.005);
    await page.click('button[data-action="play"]');
    const s = await state();
    expect(s.playing).toBe(false);
    const frozen = await shot(page);
    await frames(page, 10);
    expect((await state()).time).toBe(s.time);
    expect(diffRatio(frozen, await shot(page))).toBe(0);
    expect(await page.evaluate(() => location.hash)).toMatch(/playing=false/);

    await page.click('button[data-action="step"]');
    const stepped = await state();
    expect(stepped.time).toBeCloseTo(s.time + 1 / 30, 12);
    expect(stepped.playing).toBe(false);

    // Space toggles playing when the focus is not on a control.
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    await page.keyboard.press(' ');
    expect((await state()).playing).toBe(true);
    await page.keyboard.press(' ');
    expect((await state()).playing).toBe(false);

    await page.click('button[data-action="reset-time"]');
    expect((await state()).time).toBe(0);
    expect(problems).toEqual([]);
  });

  it('follows the real controls: arrow keys on the tilt slider, and typing a time pauses the top', async () => {
    await set({ tilt: 20, time: 0, playing: true });
    const id = await page.evaluate(() => {
      const byName = (re) =>
        [...document.querySelectorAll('.controls [aria-labelledby]')].filter((n) =>
          re.test(document.getElementById(n.getAttribute('aria-labelledby'))?.textContent ?? ''),
        );
      const slider = byName(/^tilt/).find((n) => n.getAttribute('role') === 'slider');
      const time = byName(/^time/).find((n) => n.tagName === 'INPUT');
      if (!slider || !time) return null;
      slider.id = 'tilt-slider';
      time.id = 'time-input';
      return 'ok';
    });
    expect(id).toBe('ok');
    await page.focus('#tilt-slider');
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
    expect((await state()).tilt).toBe(24);
    expect(await page.evaluate(() => location.hash)).toMatch(/tilt=24/);

    await selectAll(page, '#time-input');
    await page.keyboard.type('2.5');
    await page.keyboard.press('Enter');
    const s = await state();
    expect(s.time).toBeCloseTo(2.5, 12);
    expect(s.playing).toBe(false);
    expect(maxDiff(model(s), await matrix())).toBeLessThan(1e-12);
    expect(problems).toEqual([]);
  });

  it('restores the pose from a link with a time in it (and stays paused there)', async () => {
    const hash = '#spin=-300&precession=45&tilt=40&time=2.25';
    const second = await openDemo('spinning-top', { hash, width: 800, height: 600 });
    const s = await second.page.evaluate(() => ({ ...window.demo.state }));
    expect(s).toMatchObject({ spin: -300, precession: 45, tilt: 40, time: 2.25, playing: false });
    const m = await second.page.evaluate(() => Array.from(window.demo.mesh.worldMatrix));
    expect(maxDiff(model(s), m)).toBeLessThan(1e-12);
    await frames(second.page, 10);
    expect(await second.page.evaluate(() => window.demo.state.time)).toBe(2.25);
    expect(await second.page.evaluate(() => location.hash)).toMatch(/playing=false&time=2\.25/);
    const fromLink = await shot(second.page);
    expect(second.problems).toEqual([]);
    await second.close();
    await page.bringToFront(); // a background page is not painted, so it cannot be shot
    await set({ spin: -300, precession: 45, tilt: 40, time: 2.25 });
    expect(diffRatio(fromLink, await shot(page))).toBeLessThanOrEqual(0.005);
    expect(problems).toEqual([]);
  });
});

describe('the spinning top for ten simulated minutes', () => {
  it(
    'keeps its axis unit length and matches the closed form at every minute',
    { timeout: 150_000 },
    async () => {
      // The ten minutes draw 3,000 frames: a small picture keeps that quick.
      await page.setViewport({ width: 480, height: 400 });
      const spin = 1440;
      const precession = -355;
      const tilt = 37;
      await page.evaluate((p) => window.demo.set(p), { spin, precession, tilt, time: 0, playing: false });
      // 60 frames per simulated second would be 36,000 renders (each frame goes through set()
      // and draws); the page's tick is frame-rate independent, so the ten minutes run at 5
      // frames per second: 3,000 frames of dt = 0.2 s, a step that is not exact in binary, so
      // the time is a sum of 3,000 rounded terms.
      const dt = 0.2;
      const perMinute = 300;
      let worstLength = 0;
      let worstPose = 0;
      for (let minute = 1; minute <= 10; minute++) {
        const r = await page.evaluate(
          (n, step) => {
            const s = window.demo.runFrames(n, step);
            const M = window.demo.mesh.matrix;
            return { time: s.time, playing: s.playing, axis: window.demo.axis, m: Array.from(M) };
          },
          perMinute,
          dt,
        );
        expect(r.playing).toBe(false);
        // The simulated time is the sum of the frames' dt: no time is lost or gained.
        expect(Math.abs(r.time - minute * 60)).toBeLessThan(1e-9);
        const length = Math.hypot(...r.axis);
        worstLength = Math.max(worstLength, Math.abs(length - 1));
        // The pose at the summed time, against the closed form M(t) (the oracle above).
        const err = maxDiff(model({ spin, precession, tilt, time: r.time }), r.m);
        worstPose = Math.max(worstPose, err);
        const a = axisOf({ precession, tilt, time: r.time });
        expect(Math.max(...r.axis.map((v, i) => Math.abs(v - a[i]))), `minute ${minute}`).toBeLessThan(1e-9);
      }
      expect(worstLength).toBeLessThan(1e-9);
      expect(worstPose).toBeLessThan(1e-9);
      // The same moment reached directly gives the same pose as ten minutes of frames.
      const direct = await page.evaluate(() => {
        const t = window.demo.state.time;
        window.demo.set({ time: 0 });
        window.demo.set({ time: t });
        return Array.from(window.demo.mesh.matrix);
      });
      const after = await page.evaluate(() => Array.from(window.demo.mesh.matrix));
      expect(after).toEqual(direct);
      expect(await page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
      expect(problems).toEqual([]);
      await page.setViewport({ width: 800, height: 600 });
    },
  );
});

// What every demo page does, on this file's page.
everyDemoPage('spinning-top', () => ({ page, problems }));
