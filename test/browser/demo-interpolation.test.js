// The interpolation page: the drawn airplanes against closed forms computed here (the
// lesson's Euler matrix, quaternion products, the slerp and nlerp angle laws), the real
// lil-gui t slider, play, the speed chart's pixels, and the URL hash.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { openPage, frames, until } from './setup/page.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { axisAngleQuat, hamilton, yxzMatrix } from '../oracles.js';

const DEG = Math.PI / 180;
const URL_PATH = '/examples/interpolation/index.html';

// The oracles (test/oracles.js): the lesson's YXZ matrix, the Hamilton product, axis quaternions.
const lessonR = yxzMatrix;
const qmul = hamilton;
const axisQ = axisAngleQuat;
// y-x-z Euler angles (degrees) as the product qy(α)·qx(β)·qz(γ).
const keyQ = (a, b, g) => qmul(qmul(axisQ(1, a * DEG), axisQ(0, b * DEG)), axisQ(2, g * DEG));
// Angle turned along the path from a to b: 2·atan2(|v|, w) of conj(a)·b, in [0, 2π].
function relAngle(a, b) {
  const r = qmul([-a[0], -a[1], -a[2], a[3]], b);
  return 2 * Math.atan2(Math.hypot(r[0], r[1], r[2]), r[3]);
}

const KEYS = { a1: -30, b1: -20, g1: 10, a2: 120, b2: 50, g2: 90 };

let h;
beforeAll(async () => {
  h = await openPage(URL_PATH, { width: 1280, height: 800, waitFor: () => window.demo && window.demo.ready });
  expect(await h.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
});
afterAll(() => h?.close());

const read = (partial) =>
  h.page.evaluate((p) => {
    window.demo.set(p);
    const out = {};
    for (const [m, mesh] of Object.entries(window.demo.meshes)) out[m] = { q: Array.from(mesh.quaternion), world: Array.from(mesh.worldMatrix) };
    return out;
  }, partial);

/** Upper 3x3 rows of a world matrix, divided by the page's uniform airplane scale. */
function rotationRows(world) {
  const s = Math.hypot(world[0], world[1], world[2]);
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => world[c * 4 + r] / s));
}
const expectRows = (A, B, tol) => {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(Math.abs(A[r][c] - B[r][c])).toBeLessThan(tol);
};

describe('interpolation page', () => {
  it('draws three airplanes with labels, a chart and a formula, without errors', async () => {
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.02);
    const labels = await h.page.$$eval('.interp-label', (n) => n.map((e) => e.textContent));
    expect(labels).toEqual(['Euler-angle lerp', 'quaternion nlerp', 'quaternion slerp']);
    expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(2);
    expect(await h.page.evaluate(() => window.demo.renderer.gl.getError())).toBe(0);
    expect(h.problems).toEqual([]);
  });

  it('starts at key 1 and ends at key 2 for every method (the drawn matrices)', async () => {
    const R1 = lessonR(KEYS.a1 * DEG, KEYS.b1 * DEG, KEYS.g1 * DEG);
    const R2 = lessonR(KEYS.a2 * DEG, KEYS.b2 * DEG, KEYS.g2 * DEG);
    for (const shortest of [true, false]) {
      const at0 = await read({ ...KEYS, shortest, t: 0 });
      const at1 = await read({ t: 1 });
      for (const m of ['euler', 'nlerp', 'slerp']) {
        expectRows(rotationRows(at0[m].world), R1, 1e-6);
        expectRows(rotationRows(at1[m].world), R2, 1e-6);
      }
    }
  });

  it('slerp turns linearly in t, nlerp by 2·atan2(t sin Ω, 1 − t + t cos Ω), Euler lerp through the lerped angles', async () => {
    const q1 = keyQ(KEYS.a1, KEYS.b1, KEYS.g1);
    const q2 = keyQ(KEYS.a2, KEYS.b2, KEYS.g2);
    const dot = q1.reduce((s, v, i) => s + v * q2[i], 0);
    for (const shortest of [true, false]) {
      // Ω: half the turn the quaternion methods make (the short way, or the long way round).
      const toward = (shortest ? dot >= 0 : dot < 0) ? q2 : q2.map((v) => -v);
      const omega = relAngle(q1, toward) / 2;
      await read({ ...KEYS, shortest, t: 0 });
      for (let i = 0; i <= 10; i++) {
        const t = i / 10;
        const r = await read({ t });
        expect(Math.abs(relAngle(q1, r.slerp.q) - 2 * t * omega)).toBeLessThan(1e-9);
        const predicted = 2 * Math.atan2(t * Math.sin(omega), 1 - t + t * Math.cos(omega));
        expect(Math.abs(relAngle(q1, r.nlerp.q) - predicted)).toBeLessThan(1e-9);
        const [a, b, g] = [[KEYS.a1, KEYS.a2], [KEYS.b1, KEYS.b2], [KEYS.g1, KEYS.g2]].map(([u, v]) => ((1 - t) * u + t * v) * DEG);
        expectRows(rotationRows(r.euler.world), lessonR(a, b, g), 1e-6);
      }
      if (!shortest) expect(2 * omega).toBeGreaterThan(Math.PI); // the long way round
    }
    // The readout states the same numbers the student should see.
    await read({ shortest: true, t: 0.5 });
    const theta = await h.page.$eval('[data-readout="theta"] .value', (n) => n.textContent);
    const omega = relAngle(q1, dot >= 0 ? q2 : q2.map((v) => -v)) / 2;
    expect(theta).toContain(`${((2 * omega) / DEG).toFixed(2)}°`);
  });

  it('α from −170° to 170°: the Euler lerp swings 340°, slerp turns 20°', async () => {
    const r = await read({ a1: -170, b1: 0, g1: 0, a2: 170, b2: 0, g2: 0, shortest: true, t: 0.5 });
    const q1 = keyQ(-170, 0, 0);
    expect(relAngle(q1, r.euler.q) / DEG).toBeCloseTo(170, 6);
    expect(relAngle(q1, r.slerp.q) / DEG).toBeCloseTo(10, 6);
    const turned = await h.page.$eval('[data-readout="turned"] .vector', (n) => n.textContent);
    expect(turned).toMatch(/Euler 170\.00/);
    expect(turned).toMatch(/slerp 10\.00/);
  });

  it('plots slerp as a flat line and the Euler lerp as a curve', async () => {
    await read({ ...KEYS, shortest: true, t: 0.3 });
    const spans = await h.page.evaluate(() => {
      const c = document.querySelector('.speed-chart');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const find = (rgb) => {
        let yMin = Infinity, yMax = -Infinity, xMin = Infinity, xMax = -Infinity;
        for (let y = 0; y < c.height; y++)
          for (let x = 0; x < c.width; x++) {
            const i = 4 * (y * c.width + x);
            if (Math.abs(d[i] - rgb[0]) < 30 && Math.abs(d[i + 1] - rgb[1]) < 30 && Math.abs(d[i + 2] - rgb[2]) < 30 && d[i + 3] > 200) {
              yMin = Math.min(yMin, y); yMax = Math.max(yMax, y); xMin = Math.min(xMin, x); xMax = Math.max(xMax, x);
            }
          }
        return { height: yMax - yMin, width: xMax - xMin, canvas: c.width };
      };
      return { slerp: find([0x00, 0x89, 0x7b]), euler: find([0xe0, 0x7b, 0x00]) };
    });
    expect(spans.slerp.width).toBeGreaterThan(spans.slerp.canvas * 0.7);
    expect(spans.slerp.height).toBeLessThan(6);
    expect(spans.euler.height).toBeGreaterThan(20);
  });

  it('moves t with the keyboard on the real slider, pauses, and the picture follows', async () => {
    await read({ ...KEYS, t: 0.5, playing: false });
    const id = await h.page.evaluate(() => {
      // lil-gui 0.21 prefixes its classes with lil-; older versions do not.
      const c = [...document.querySelectorAll('.controls .lil-controller, .controls .controller')].find((n) => n.textContent.includes('t (0'));
      if (!c) return false;
      c.querySelector('.lil-slider, .slider').id = 't-slider';
      return true;
    });
    expect(id).toBe(true);
    const before = await shot(h.page);
    await h.page.focus('#t-slider');
    await h.page.keyboard.press('PageUp');
    await h.page.keyboard.press('ArrowRight');
    const state = await h.page.evaluate(() => ({ ...window.demo.state }));
    expect(state.t).toBeCloseTo(0.61, 9);
    expect(await h.page.evaluate(() => location.hash)).toMatch(/t=0\.61/);
    expect(diffRatio(before, await shot(h.page))).toBeGreaterThan(0.001);
  });

  it('plays and pauses with the button', async () => {
    await read({ t: 0.2, playing: false });
    await h.page.click('button[data-action="play"]');
    await until(h.page, () => Math.abs(window.demo.state.t - 0.2) > 0.001);
    const s = await h.page.evaluate(() => ({ ...window.demo.state }));
    expect(s.playing).toBe(true);
    expect(s.t).not.toBeCloseTo(0.2, 3);
    await h.page.click('button[data-action="play"]');
    const t1 = await h.page.evaluate(() => window.demo.state.t);
    await frames(h.page, 10);
    expect(await h.page.evaluate(() => window.demo.state)).toMatchObject({ playing: false, t: t1 });
    expect(h.problems).toEqual([]);
  });

  it('restores keys, t and shortest from the URL hash', async () => {
    const hash = '#a1=10&b1=20&g1=30&a2=-40&b2=50&g2=-60&t=0.25&playing=false&shortest=false&axes=false';
    const other = await openPage(URL_PATH + hash, { width: 900, height: 600, waitFor: () => window.demo && window.demo.ready });
    await other.page.evaluate(() => window.demo.ready);
    const s = await other.page.evaluate(() => ({ ...window.demo.state }));
    expect(s).toMatchObject({ a1: 10, b1: 20, g1: 30, a2: -40, b2: 50, g2: -60, t: 0.25, playing: false, shortest: false, axes: false });
    expect(await other.page.evaluate(() => location.hash)).toBe(hash);
    // Switching language changes the labels and the chart caption.
    await other.page.click('button.lang');
    // The canvas labels are rewritten on the next drawn frame, which can come late under load.
    await other.page
      .waitForFunction(() => /[\u4e00-\u9fff]/.test(document.querySelector('.interp-label')?.textContent ?? ''), { timeout: 10_000 })
      .catch(() => {});
    expect(await other.page.$eval('.interp-label', (n) => n.textContent)).toMatch(/[\u4e00-\u9fff]/);
    expect(await other.page.$eval('.chart-caption', (n) => n.textContent)).toMatch(/角速度/);
    await other.page.evaluate(() => localStorage.removeItem('gyrogl.lang'));
    expect(other.problems).toEqual([]);
    await other.close();
  });
});
