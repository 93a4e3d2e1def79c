// The interpolation page: the drawn airplanes against closed forms computed here (the
// lesson's Euler matrix, quaternion products, the slerp and nlerp angle laws), the real
// lil-gui t slider, play, the speed chart's pixels, and the URL hash. The four-key view:
// both paths through the keys, piecewise slerp's constant speeds, the chart's |ω| against
// finite differences of the drawn quaternions, slerp's jump and the spline's continuity at
// the keys measured on those quaternions, and hostile links.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openPage, frames, until } from './setup/page.js';
import { expectCleanClose } from './setup/demo.js';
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
    // A link made before the four-key view opens the two-key view at the same pose; the page
    // then writes every parameter into the hash, the old ones with the link's values.
    expect(s.keys).toBe('2');
    const written = new URLSearchParams((await other.page.evaluate(() => location.hash)).slice(1));
    for (const [key, value] of new URLSearchParams(hash.slice(1))) expect(written.get(key), key).toBe(value);
    const q = await other.page.evaluate(() => Array.from(window.demo.meshes.slerp.quaternion));
    const q1 = keyQ(10, 20, 30);
    const q2 = keyQ(-40, 50, -60);
    const dot = q1.reduce((sum, v, i) => sum + v * q2[i], 0);
    const toward = dot < 0 ? q2 : q2.map((v) => -v); // shortest=false: the long way round
    expect(Math.abs(relAngle(q1, q) - 0.25 * relAngle(q1, toward))).toBeLessThan(1e-9);
    // Switching language changes the labels and the chart caption.
    await other.page.click('button.lang');
    // The canvas labels are rewritten on the next drawn frame, which can come late under load.
    await other.page
      .waitForFunction(() => /[\u4e00-\u9fff]/.test(document.querySelector('.interp-label')?.textContent ?? ''), { timeout: 10_000 })
      .catch(() => {});
    expect(await other.page.$eval('.interp-label', (n) => n.textContent)).toMatch(/[\u4e00-\u9fff]/);
    expect(await other.page.$eval('.chart-caption', (n) => n.textContent)).toMatch(/角速度/);
    await expectCleanClose(other);
  });
});

// ---- the four-key view: piecewise slerp and the rotation spline ----

const KEYS4 = { keys: '4', ...KEYS, a3: 150, b3: 20, g3: 30, a4: 60, b4: -10, g4: -40 };
const EULERS4 = [1, 2, 3, 4].map((n) => [KEYS4[`a${n}`], KEYS4[`b${n}`], KEYS4[`g${n}`]]);
const TIMES4 = [0, 1 / 3, 2 / 3, 1];
const RAD = 180 / Math.PI;

/** The rotation angle between two orientations (q and −q the same), radians in [0, π]. */
const distance = (a, b) => {
  const x = relAngle(a, b);
  return Math.min(x, 2 * Math.PI - x);
};
/** The rotation vector of conj(a)·b, the short way: the body-axes turn from a to b. */
function turnVector(a, b) {
  let r = qmul([-a[0], -a[1], -a[2], a[3]], b);
  if (r[3] < 0) r = r.map((v) => -v);
  const s = Math.hypot(r[0], r[1], r[2]);
  const angle = 2 * Math.atan2(s, r[3]);
  return s === 0 ? [0, 0, 0] : [0, 1, 2].map((i) => (r[i] / s) * angle);
}

/** The drawn quaternions of both four-key airplanes at each t (one page call). */
const quatsAt = (ts) =>
  h.page.evaluate((list) => {
    const m = window.demo.meshes;
    return list.map((t) => {
      window.demo.set({ t });
      return { piecewise: Array.from(m.piecewise.quaternion), spline: Array.from(m.spline.quaternion) };
    });
  }, ts);

describe('interpolation page, four keys', () => {
  const keyQs = EULERS4.map(([a, b, g]) => keyQ(a, b, g));
  // The step angles θᵢ from key i to key i + 1, and slerp's speeds θᵢ/Δt (degrees per unit t).
  const slerpSpeeds = keyQs.slice(1).map((q, i) => (distance(keyQs[i], q) / (TIMES4[i + 1] - TIMES4[i])) * RAD);

  it('shows two labelled airplanes, a chart of both and the formulas', async () => {
    await read({ ...KEYS, keys: '2', t: 0.4 });
    const two = await shot(h.page);
    await read({ ...KEYS4, t: 0.4 });
    expect(diffRatio(two, await shot(h.page))).toBeGreaterThan(0.01);
    expect(await h.page.$$eval('.interp-label', (n) => n.map((e) => e.textContent))).toEqual(['piecewise slerp', 'rotation spline']);
    expect(await h.page.$$eval('.interp-legend .legend-name', (n) => n.map((e) => e.textContent))).toEqual(['piecewise slerp', 'rotation spline']);
    const controls = await h.page.$$eval('.controls .lil-controller, .controls .controller', (n) => n.map((c) => c.textContent));
    expect(controls.some((t) => t.includes('key 4 γ4'))).toBe(true);
    expect(controls.some((t) => t.includes('t (0 = key 1, 1 = key 4)'))).toBe(true);
    expect(await h.page.$eval('canvas', (c) => c.getAttribute('aria-label'))).toMatch(/four key orientations/);
    expect(await h.page.$$eval('.formula .katex', (n) => n.length)).toBeGreaterThan(2);
    expect(h.problems).toEqual([]);
  });

  it('passes through the four keys, and piecewise slerp turns at θᵢ/Δt between them (the drawn matrices)', async () => {
    await read({ ...KEYS4, t: 0 });
    for (const [i, t] of TIMES4.entries()) {
      const r = await read({ t });
      const R = lessonR(...EULERS4[i].map((v) => v * DEG));
      expectRows(rotationRows(r.piecewise.world), R, 1e-6);
      expectRows(rotationRows(r.spline.world), R, 1e-6);
    }
    for (let i = 0; i < 3; i++) {
      for (const u of [0.25, 0.5, 0.9]) {
        const t = TIMES4[i] + u * (TIMES4[i + 1] - TIMES4[i]);
        const r = await read({ t });
        expect(Math.abs(distance(keyQs[i], r.piecewise.q) * RAD - u * (TIMES4[i + 1] - TIMES4[i]) * slerpSpeeds[i])).toBeLessThan(1e-7);
      }
    }
  });

  it('plots |ω| as the finite differences of the drawn quaternions, with both sides of each key', async () => {
    await read({ ...KEYS4, t: 0 });
    const chart = await h.page.evaluate(() => window.demo.info.keyframeChart);
    const n = chart.t.length;
    const dt = 1e-5;
    // Sample s is measured inside its own interval: backward at an interval's end (the time
    // comes again as the next interval's start, or it is t = 1), forward at its start.
    const picks = [];
    for (let s = 0; s < n; s += 1) {
      const t = chart.t[s];
      const end = s === n - 1 || chart.t[s + 1] === t;
      const start = s === 0 || chart.t[s - 1] === t;
      if (!(end || start || s % 9 === 0)) continue;
      picks.push({ s, t0: end ? t - 2 * dt : start ? t : t - dt, t1: end ? t : start ? t + 2 * dt : t + dt });
    }
    expect(picks.filter((p) => [1 / 3, 2 / 3].includes(chart.t[p.s])).length).toBe(4);
    const q = await quatsAt(picks.flatMap((p) => [p.t0, p.t1]));
    let worst = 0;
    for (const [j, p] of picks.entries()) {
      for (const path of ['piecewise', 'spline']) {
        const fd = (distance(q[2 * j][path], q[2 * j + 1][path]) / (p.t1 - p.t0)) * RAD;
        // one-sided differences are off by ½·dt·|ω̇|: allow 0.05 °/t on speeds of hundreds
        worst = Math.max(worst, Math.abs(fd - chart.speeds[path][p.s]));
        expect(Math.abs(fd - chart.speeds[path][p.s]), `${path} at t = ${chart.t[p.s]}`).toBeLessThan(0.05);
      }
    }
    expect(worst).toBeGreaterThan(0); // the comparison did measure something
    for (const [i, v] of slerpSpeeds.entries()) expect(chart.speeds.piecewise[i * (n / 3) + 1]).toBeCloseTo(v, 6);
  });

  it('slerp’s angular velocity jumps at keys 2 and 3; the spline’s is continuous (measured on the drawn quaternions)', async () => {
    await read({ ...KEYS4, t: 0 });
    const dt = 1e-5;
    for (const k of [1, 2]) {
      const tk = TIMES4[k];
      const [before, at, after] = await quatsAt([tk - dt, tk, tk + dt]);
      const jump = {};
      for (const path of ['piecewise', 'spline']) {
        const left = turnVector(before[path], at[path]).map((v) => (v / dt) * RAD);
        const right = turnVector(at[path], after[path]).map((v) => (v / dt) * RAD);
        jump[path] = { left: Math.hypot(...left), right: Math.hypot(...right), vector: Math.hypot(...left.map((v, i) => v - right[i])) };
      }
      // slerp: the speeds of the two intervals, a jump of tens of degrees per unit t
      expect(jump.piecewise.left).toBeCloseTo(slerpSpeeds[k - 1], 2);
      expect(jump.piecewise.right).toBeCloseTo(slerpSpeeds[k], 2);
      expect(jump.piecewise.vector).toBeGreaterThan(30);
      // spline: the same angular velocity vector on both sides, to the differencing error
      expect(jump.spline.vector).toBeLessThan(0.2);
      expect(jump.spline.vector).toBeLessThan(jump.piecewise.vector / 100);
    }
    // The readout states slerp's two speeds at key 2.
    const text = await h.page.$eval('[data-readout="jumps"] .value', (n) => n.textContent);
    expect(text).toContain(`from ${slerpSpeeds[0].toFixed(1)} to ${slerpSpeeds[1].toFixed(1)}`);
  });

  it('round-trips the four keys through the URL hash, in Chinese too, with the pose in words', async () => {
    await read({ ...KEYS4, a3: -75, g4: 12, t: 0.37 });
    const hash = await h.page.evaluate(() => location.hash);
    expect(hash).toMatch(/keys=4/);
    expect(hash).toMatch(/a3=-75/);
    const want = await quatsAt([0.37]);
    const other = await openPage(URL_PATH + hash, { width: 900, height: 600, waitFor: () => window.demo && window.demo.ready });
    expect(await other.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    expect(await other.page.evaluate(() => ({ ...window.demo.state }))).toMatchObject({ ...KEYS4, a3: -75, g4: 12, t: 0.37 });
    expect(await other.page.evaluate(() => location.hash)).toBe(hash);
    const got = await other.page.evaluate(() => ({ piecewise: Array.from(window.demo.meshes.piecewise.quaternion), spline: Array.from(window.demo.meshes.spline.quaternion) }));
    expect(got).toEqual(want[0]);
    expect(await other.page.evaluate(() => window.demo.notices.length)).toBe(0);
    await other.page.click('button.lang');
    await other.page
      .waitForFunction(() => /旋转样条/.test(document.querySelector('[data-pose]')?.textContent ?? ''), { timeout: 10_000 })
      .catch(() => {});
    const zh = await other.page.evaluate(() => ({
      labels: [...document.querySelectorAll('.interp-label')].map((n) => n.textContent),
      pose: document.querySelector('[data-pose]').textContent,
      jumps: document.querySelector('[data-readout="jumps"] .value').textContent,
    }));
    expect(zh.labels).toEqual(['分段 slerp', '旋转样条']);
    expect(zh.pose).toMatch(/^分段 slerp：机头.*；旋转样条：机头/);
    expect(zh.jumps).toMatch(/样条/);
    await expectCleanClose(other);
  });

  it('opens a hostile link at the defaults of the bad values, says so, and stays usable', async () => {
    const hash =
      '#keys=5&a1=-30&a3=NaN&b3=Infinity&g3=abc&a4=1e999&b4=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&__proto__=1&constructor=2&t=0.4';
    const other = await openPage(URL_PATH + hash, { width: 900, height: 600, waitFor: () => window.demo && window.demo.ready });
    expect(await other.page.evaluate(() => window.demo.ready)).toEqual({ ok: true });
    const r = await other.page.evaluate(() => {
      const { state, schema } = window.demo;
      const defaults = Object.fromEntries(Object.entries(schema).map(([k, s]) => [k, s.default]));
      return {
        state: { ...state },
        defaults,
        proto: Object.getPrototypeOf(state) === Object.prototype,
        notices: window.demo.notices.map((n) => ({ en: n.text.en, shown: n.shown })),
        shown: document.querySelector('.notices .notice')?.textContent ?? '',
        injected: document.querySelectorAll('.notices img').length,
        finite: Object.values(window.demo.info.quaternions).flat().every(Number.isFinite),
      };
    });
    for (const key of ['keys', 'a3', 'b3', 'g3', 'a4', 'b4']) expect(r.state[key], key).toBe(r.defaults[key]);
    expect(r.state.t).toBe(0.4);
    expect(r.proto).toBe(true);
    expect(r.finite).toBe(true);
    expect(r.injected).toBe(0);
    expect(r.notices).toHaveLength(1);
    expect(r.notices[0].shown).toBe(true);
    for (const key of ['keys', 'a3', 'b3', 'g3', 'a4', 'b4', '__proto__', 'constructor']) expect(r.notices[0].en).toContain(key);
    expect(r.shown).toContain('defaults');
    // still usable: the page takes a good state afterwards
    await other.page.evaluate(() => window.demo.set({ keys: '4', a3: 10, t: 0.5 }));
    expect(await other.page.evaluate(() => window.demo.info.keyframes.quats.flat().every(Number.isFinite))).toBe(true);
    expect(other.problems).toEqual([]);
    await other.close();
  });
});

// What every demo page does, on this file's page.
everyDemoPage('interpolation', () => h);
