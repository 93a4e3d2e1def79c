// The affine page (docs/lesson.md#affine-transforms to #elementary-rotations): the model matrix is the product of
// T, R = Ry(α)·Rx(β)·Rz(γ) and S in the selected order, and the picture shows that the
// order matters exactly when the matrices differ. The oracle is written here from the
// lesson's closed forms, in plain row-major arrays.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openPage } from './setup/page.js';
import { openDemo } from './setup/demo.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { Rx, Ry, Rz, affineRows, mul, quatMatrix } from '../oracles.js';

const DEG = Math.PI / 180;
const URL = '/examples/affine/index.html';
const ready = () => window.demo && window.demo.ready;
const ORDERS = ['TRS', 'TSR', 'RTS', 'RST', 'STR', 'SRT'];

// ---- the oracle: 4×4 row-major matrices from docs/lesson.md ----
const translation = (x, y, z) => [
  [1, 0, 0, x],
  [0, 1, 0, y],
  [0, 0, 1, z],
  [0, 0, 0, 1],
];
const scaling = (x, y, z) => [
  [x, 0, 0, 0],
  [0, y, 0, 0],
  [0, 0, z, 0],
  [0, 0, 0, 1],
];
/** R = Ry(α)·Rx(β)·Rz(γ) as a row-major 3×3. */
const rotation = (p) => mul(Ry(p.alpha * DEG), Rx(p.beta * DEG), Rz(p.gamma * DEG));
function expected(p, order) {
  const f = {
    T: translation(p.tx, p.ty, p.tz),
    R: affineRows(rotation(p)),
    S: scaling(p.sx, p.sy, p.sz),
  };
  return mul(mul(f[order[0]], f[order[1]]), f[order[2]]);
}
/** Largest difference between a row-major oracle and a column-major gyrogl matrix. */
function maxDiff(rowMajor, colMajor) {
  let d = 0;
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(rowMajor[r][c] - colMajor[c * 4 + r]));
  return d;
}

// Deterministic pseudo-random parameters (a test that fails can be re-run as is).
function rng(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}
const round = (v, step) => Math.round(v / step) * step;

let page, problems, close;
const set = (partial) => page.evaluate((p) => window.demo.set(p), partial);
const matrix = () => page.evaluate(() => Array.from(window.demo.mesh.worldMatrix));
const picture = () => shot(page);

beforeAll(async () => {
  ({ page, problems, close } = await openPage(URL, { width: 900, height: 600, waitFor: ready }));
  expect(await page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
});
afterAll(async () => {
  await close();
});

describe('affine page', () => {
  it('starts at the identity with composition T·R·S and draws the airplane', async () => {
    const state = await page.evaluate(() => ({ ...window.demo.state }));
    expect(state).toMatchObject({ tx: 0, ty: 0, tz: 0, sx: 1, sy: 1, sz: 1, alpha: 0, beta: 0, gamma: 0, composition: 'TRS' });
    expect(maxDiff(expected(state, 'TRS'), await matrix())).toBe(0);
    expect(coverage(await picture())).toBeGreaterThan(0.01);
    expect(await page.evaluate(() => window.demo.mesh.matrixAutoUpdate)).toBe(false);
    expect(problems).toEqual([]);
  });

  it('has mesh.worldMatrix = the product in the selected order, for random parameters (1e-12)', async () => {
    const r = rng(20240522);
    for (let i = 0; i < 12; i++) {
      const p = {
        tx: round(r() * 10 - 5, 0.1),
        ty: round(r() * 10 - 5, 0.1),
        tz: round(r() * 10 - 5, 0.1),
        sx: round(0.1 + r() * 2.9, 0.1),
        sy: round(0.1 + r() * 2.9, 0.1),
        sz: round(0.1 + r() * 2.9, 0.1),
        alpha: round(r() * 360 - 180, 1),
        beta: round(r() * 360 - 180, 1),
        gamma: round(r() * 360 - 180, 1),
        composition: ORDERS[i % ORDERS.length],
      };
      const state = await set(p);
      const m = await matrix();
      expect(maxDiff(expected(state, p.composition), m), JSON.stringify(p)).toBeLessThan(1e-12);
      // T·R·S is an order none of the others agrees with here (t, R and S are all generic).
      if (p.composition !== 'TRS') expect(maxDiff(expected(state, 'TRS'), m)).toBeGreaterThan(1e-3);
      // The quaternion readout (3 decimals) is the same rotation (docs/lesson.md#quaternion-matrix).
      const q = await page.$eval('[data-readout="quaternion"] .vector', (n) => n.textContent.match(/-?\d+\.\d+/g).map(Number));
      const Rq = quatMatrix(q);
      const Ro = rotation(state);
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) expect(Math.abs(Rq[a][b] - Ro[a][b])).toBeLessThan(1e-2);
      // The readout shows the same matrix (3 decimals), row by row.
      const cells = await page.$$eval('[data-readout="model"] td', (tds) => tds.map((td) => Number(td.textContent)));
      const oracle = expected(state, p.composition);
      expect(cells).toHaveLength(16);
      cells.forEach((v, k) => expect(Math.abs(v - oracle[Math.floor(k / 4)][k % 4])).toBeLessThan(6e-4));
    }
    expect(problems).toEqual([]);
  });

  it('draws a different picture for R·T·S than for T·R·S when R and t are not trivial', async () => {
    const base = { tx: 2.5, ty: 0.5, tz: -1, sx: 1, sy: 1, sz: 1, alpha: 70, beta: 20, gamma: 0 };
    await set({ ...base, composition: 'TRS' });
    const trs = await picture();
    expect(await page.evaluate(() => window.demo.ghost.visible)).toBe(false);
    await set({ composition: 'RTS' });
    const rts = await picture();
    expect(diffRatio(trs, rts)).toBeGreaterThan(0.01);
    // The ghost (T·R·S) is on, and it is what makes part of the difference.
    expect(await page.evaluate(() => window.demo.ghost.visible)).toBe(true);
    const words = await page.$eval('[data-readout="order"]', (n) => n.textContent);
    expect(words).toMatch(/R·t/);
    expect(problems).toEqual([]);
  });

  it('draws the same picture when the orders give the same matrix (R = I, uniform S), and not for S·T', async () => {
    const base = { tx: 2, ty: 1, tz: -1.5, sx: 1.5, sy: 1.5, sz: 1.5, alpha: 0, beta: 0, gamma: 0 };
    await set({ ...base, composition: 'TRS' });
    const trs = await picture();
    for (const order of ['TSR', 'RTS']) {
      const state = await set({ composition: order });
      expect(maxDiff(expected(state, 'TRS'), await matrix())).toBe(0);
      expect(await page.evaluate(() => window.demo.ghost.visible)).toBe(false);
      expect(diffRatio(trs, await picture()), order).toBeLessThan(0.0005);
      expect(await page.$eval('[data-readout="order"]', (n) => n.textContent)).toMatch(/still equals T·R·S/);
    }
    // S·T·R scales the offset too: t becomes S·t, unless t = 0 or s = 1.
    const state = await set({ composition: 'STR' });
    const m = await matrix();
    expect(m[12]).toBeCloseTo(1.5 * 2, 12);
    expect(maxDiff(expected(state, 'TRS'), m)).toBeGreaterThan(0.5);
    expect(diffRatio(trs, await picture())).toBeGreaterThan(0.01);
    // With t = 0 and a uniform scale, S·R·T = R·S (scalars commute with R): same picture even with a turn.
    await set({ tx: 0, ty: 0, tz: 0, alpha: 40, beta: -30, gamma: 25, composition: 'TRS' });
    const turned = await picture();
    await set({ composition: 'SRT' });
    expect(diffRatio(turned, await picture())).toBeLessThan(0.0005);
    expect(problems).toEqual([]);
  });

  it('says when the columns stop being perpendicular (shear): non-uniform S after R', async () => {
    await set({ tx: 0, ty: 0, tz: 0, sx: 2, sy: 0.5, sz: 1, alpha: 0, beta: 0, gamma: 45, composition: 'TRS' });
    expect(await page.$eval('[data-readout="shear"] .value', (n) => n.className)).toMatch(/ok/);
    await set({ composition: 'TSR' });
    expect(await page.$eval('[data-readout="shear"] .value', (n) => n.className)).toMatch(/warn/);
    // Independent check: columns 0 and 1 of S·R are not perpendicular.
    const m = await matrix();
    const dot = m[0] * m[4] + m[1] * m[5] + m[2] * m[6];
    expect(Math.abs(dot)).toBeGreaterThan(0.5);
    expect(problems).toEqual([]);
  });

  it('follows the real controls: arrow keys on the tx slider, and the composition select', async () => {
    await page.evaluate(() => window.demo.set({ tx: 0, ty: 0, tz: 0, sx: 1, sy: 1, sz: 1, alpha: 30, beta: 0, gamma: 0, composition: 'TRS' }));
    const before = await picture();
    // The slider whose accessible name starts with "tx" (lil-gui's class names vary by version).
    const id = await page.evaluate(() => {
      const slider = [...document.querySelectorAll('.controls [role="slider"]')].find((n) =>
        /^tx\b/.test(document.getElementById(n.getAttribute('aria-labelledby'))?.textContent ?? ''),
      );
      if (!slider) return null;
      slider.id = 'tx-slider';
      return slider.id;
    });
    expect(id).toBe('tx-slider');
    await page.focus('#tx-slider');
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    const state = await page.evaluate(() => ({ ...window.demo.state }));
    expect(state.tx).toBeCloseTo(0.5, 9);
    expect((await matrix())[12]).toBeCloseTo(0.5, 12);
    expect(await page.evaluate(() => location.hash)).toMatch(/tx=0\.5(&|$)/);
    expect(diffRatio(before, await picture())).toBeGreaterThan(0.0005);

    await page.select('.controls select', 'RTS');
    const s2 = await page.evaluate(() => ({ ...window.demo.state }));
    expect(s2.composition).toBe('RTS');
    expect(maxDiff(expected(s2, 'RTS'), await matrix())).toBeLessThan(1e-12);
    expect(await page.evaluate(() => location.hash)).toMatch(/composition=RTS/);
    const latex = await page.$$eval('.formula annotation', (ns) => ns.map((n) => n.textContent).join('\n'));
    expect(latex).toMatch(/M = R\\,T\\,S/);
    expect(latex).toMatch(/R_3\\,S_3 & R_3\\,\\mathbf t/);
    expect(problems).toEqual([]);
  });

  it('restores a pose from the URL hash', async () => {
    const hash = '#tx=-1.5&ty=2&tz=0.5&sx=0.5&sy=2.5&sz=1.2&alpha=-120&beta=35&gamma=80&composition=SRT';
    const second = await openDemo('affine', { hash, width: 900, height: 600 });
    const state = await second.page.evaluate(() => ({ ...window.demo.state }));
    expect(state).toMatchObject({ tx: -1.5, ty: 2, tz: 0.5, sx: 0.5, sy: 2.5, sz: 1.2, alpha: -120, beta: 35, gamma: 80, composition: 'SRT' });
    const m = await second.page.evaluate(() => Array.from(window.demo.mesh.worldMatrix));
    expect(maxDiff(expected(state, 'SRT'), m)).toBeLessThan(1e-12);
    expect(await second.page.evaluate(() => location.hash)).toBe(hash + '&axes=true');
    // The same pose set by hand draws the same picture.
    const fromUrl = await shot(second.page);
    expect(second.problems).toEqual([]);
    await second.close();
    await page.bringToFront(); // a background page is not painted, so it cannot be shot
    await set({ ...state });
    expect(diffRatio(fromUrl, await picture())).toBeLessThan(0.005);
    expect(problems).toEqual([]);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('affine', () => ({ page, problems }));
