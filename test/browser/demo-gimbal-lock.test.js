// The gimbal-lock page (docs/lesson.md#gimbal-lock): the nested rings as a scene graph, the lock identity
// R(α + δ, 90°, γ + δ) = R(α, 90°, γ) seen in matrices and pixels, the degrees of freedom,
// the lock indicator, and the two animations.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { until } from './setup/page.js';
import { openDemo, useDemo, readAfterSet } from './setup/demo.js';
import { shot, diffRatio, coverage } from './setup/pixels.js';
import { AXIS, ELEMENTARY, Rx, Ry, Rz, apply, mul, rodrigues } from '../oracles.js';

const DEG = Math.PI / 180;

// The oracles (test/oracles.js): elementary rotations, products, Rodrigues' rotation about an axis.
const E = ELEMENTARY;
const UNIT = AXIS;
const axisAngle = rodrigues;
/** The upper 3x3 of a column-major 4x4, row-major, divided by a uniform scale. */
const rot3 = (m, s = 1) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 4 + r] / s));
const maxDiff = (A, B) => Math.max(...A.flat().map((v, i) => Math.abs(v - B.flat()[i])));
const maxDiff16 = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

const h = useDemo('gimbal-lock', { width: 1100 });

/** Sets state and returns the world matrices the test needs (and the airplane's scale). */
const pose = (p) =>
  readAfterSet(h, p, (d) => {
    return {
      state: { ...d.state },
      airplane: Array.from(d.airplane.worldMatrix),
      scale: d.airplane.scale[0],
      rings: d.gimbal.rings.map((r) => Array.from(r.worldMatrix)),
      nodes: d.gimbal.nodes.map((n) => Array.from(n.worldMatrix)),
      lamp: { text: document.querySelector('.lock-lamp').textContent, locked: document.querySelector('.lock-lamp').classList.contains('locked') },
      lock: document.querySelector('[data-readout="lock"] .value').className,
      dofText: document.querySelector('[data-readout="dof"] .value').textContent,
    };
  });

/** Hides (or shows) everything but the airplane, so pixels of the airplane alone can be compared. */
const ringsVisible = (v) =>
  h.page.evaluate((v) => {
    const g = window.demo.gimbal;
    g.stand.visible = v;
    g.nodes.forEach((node, k) => {
      for (const child of node.children) if (child !== g.nodes[k + 1] && child !== g.mount) child.visible = v;
    });
    window.demo.paths.sharedAxis.mesh.visible = v && window.demo.paths.sharedAxis.mesh.visible;
    window.demo.set({});
  }, v);

describe('gimbal-lock page', () => {
  it('loads and draws, with the rings as a scene graph: outer → middle → inner → airplane', async () => {
    expect(coverage(await shot(h.page))).toBeGreaterThan(0.05);
    const chain = await h.page.evaluate(() => {
      const g = window.demo.gimbal;
      return [g.nodes[0].parent === g.root, g.nodes[1].parent === g.nodes[0], g.nodes[2].parent === g.nodes[1], g.mount.parent === g.nodes[2], window.demo.airplane.parent === g.mount, window.demo.mesh === window.demo.airplane];
    });
    expect(chain).toEqual([true, true, true, true, true, true]);
    expect(h.problems).toEqual([]);
  });

  it('the airplane turns by the lesson product Ry(α)·Rx(β)·Rz(γ); the ring axes are ω1 = y, ω2 = Ry(α)x, ω3 = Ry(α)Rx(β)z', async () => {
    for (const [a, b, g] of [[30, 20, -40], [-120, 75, 160], [5, -60, 90]]) {
      const r = await pose({ order: 'YXZ', alpha: a, beta: b, gamma: g });
      const want = mul(mul(Ry(a * DEG), Rx(b * DEG)), Rz(g * DEG));
      expect(maxDiff(rot3(r.airplane, r.scale), want)).toBeLessThan(1e-9);
      const axes = await h.page.evaluate(() => window.demo.gimbal.worldAxes());
      const w = [UNIT.y, apply(Ry(a * DEG), UNIT.x), apply(mul(Ry(a * DEG), Rx(b * DEG)), UNIT.z)];
      for (let k = 0; k < 3; k++) for (let i = 0; i < 3; i++) expect(axes[k][i]).toBeCloseTo(w[k][i], 12);
      // the readouts show the same vectors
      const shown = await h.page.$$eval('[data-readout^="axis"] .vector', (n) => n.map((e) => e.textContent));
      expect(shown[1]).toContain(w[1][0].toFixed(3).replace(/^-0\.000$/, '0.000'));
    }
  });

  it('at β = 90°, (α + d, γ + d) leaves the airplane unchanged while the outer and middle rings move', async () => {
    const base = await pose({ order: 'YXZ', alpha: 20, beta: 90, gamma: 10 });
    const picBase = await shot(h.page);
    const moved = await pose({ alpha: 60, beta: 90, gamma: 50 });
    const picMoved = await shot(h.page);
    expect(maxDiff16(base.airplane, moved.airplane)).toBeLessThan(1e-9);
    // The outer ring turned by d = 40° about y, and the middle ring with it...
    expect(maxDiff16(base.nodes[0], moved.nodes[0])).toBeGreaterThan(0.5);
    expect(maxDiff16(base.nodes[1], moved.nodes[1])).toBeGreaterThan(0.5);
    expect(maxDiff(rot3(moved.nodes[0]), Ry(60 * DEG))).toBeLessThan(1e-12);
    // ...while the inner ring, which carries the airplane, turned back by the same amount
    // about the same world axis: its world matrix (and the airplane's) did not change.
    expect(maxDiff16(base.nodes[2], moved.nodes[2])).toBeLessThan(1e-9);
    expect(diffRatio(picBase, picMoved)).toBeGreaterThan(0.005);
    // With the rings hidden, the two poses draw the same airplane pixels.
    await ringsVisible(false);
    const a = (await pose({ alpha: 20, gamma: 10 }), await shot(h.page));
    const b = (await pose({ alpha: 60, gamma: 50 }), await shot(h.page));
    expect(diffRatio(a, b)).toBeLessThanOrEqual(0.001);
    // At β = 45° the same move does turn the airplane.
    const c = (await pose({ alpha: 20, beta: 45, gamma: 10 }), await shot(h.page));
    const d = (await pose({ alpha: 60, beta: 45, gamma: 50 }), await shot(h.page));
    expect(diffRatio(c, d)).toBeGreaterThan(0.005);
    await ringsVisible(true);
    // β = -90°: the invisible move is (α + d, γ - d), the lesson's second identity.
    const m1 = await pose({ alpha: 20, beta: -90, gamma: 10 });
    const m2 = await pose({ alpha: 60, beta: -90, gamma: -30 });
    expect(maxDiff16(m1.airplane, m2.airplane)).toBeLessThan(1e-9);
    expect(h.problems).toEqual([]);
  });

  it('dof is 2 at 90° and 3 at 45°, and the lock indicator is lit exactly where dof = 2', async () => {
    expect((await pose({ beta: 90 })).state.dof).toBe(2);
    expect((await pose({ beta: 45 })).state.dof).toBe(3);
    for (const order of ['YXZ', 'ZYX']) {
      for (const beta of [-92, -91, -90.5, -89, -88.9, 0, 45, 88, 88.9, 89, 89.5, 90, 90.7, 91, 91.1, 135]) {
        const r = await pose({ order, alpha: 33, beta, gamma: -71 });
        const near = Math.abs(Math.abs(beta) - 90) <= 1;
        expect(r.state.dof, `${order} β=${beta}`).toBe(near ? 2 : 3);
        expect(r.lamp.locked, `${order} β=${beta}`).toBe(near);
        expect(r.lock).toMatch(near ? /warn/ : /ok/);
        expect(r.dofText).toContain(String(r.state.dof));
      }
    }
    const lit = await pose({ order: 'YXZ', beta: 90 });
    const off = await pose({ beta: 45 });
    expect(lit.lamp.text).not.toBe(off.lamp.text);
    // dof is reported, not settable
    const err = await h.page.evaluate(() => {
      try {
        window.demo.set({ dof: 3 });
        return '';
      } catch (e) {
        return e.message;
      }
    });
    expect(err).toMatch(/read-only/);
  });

  it('every Tait-Bryan order: the airplane follows the product, the rings are coloured by their axes', async () => {
    const orders = await h.page.evaluate(() => window.demo.schema.order.options);
    expect(orders.slice().sort()).toEqual(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
    const HEX = { x: '#d43c3c', y: '#2f9e44', z: '#2f6fd6' };
    const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
    for (const order of orders) {
      const [a, b, g] = [40, -35, 110];
      const r = await pose({ order, alpha: a, beta: b, gamma: g });
      const ax = [...order.toLowerCase()];
      const want = mul(mul(E[ax[0]](a * DEG), E[ax[1]](b * DEG)), E[ax[2]](g * DEG));
      expect(maxDiff(rot3(r.airplane, r.scale), want), order).toBeLessThan(1e-9);
      expect(maxDiff(rot3(r.nodes[0]), E[ax[0]](a * DEG)), order).toBeLessThan(1e-12);
      const colors = await h.page.evaluate(() => window.demo.gimbal.rings.map((m) => Array.from(m.program.uniforms.uColor.value)));
      colors.forEach((c, k) => c.forEach((v, i) => expect(v, `${order} ring ${k}`).toBeCloseTo(rgb(HEX[ax[k]])[i], 6)));
      const locked = await pose({ beta: 90 });
      expect(locked.state.dof, order).toBe(2);
    }
    await pose({ order: 'YXZ' });
  });

  it('moves with the keyboard on the beta slider, and the URL follows', async () => {
    await pose({ order: 'YXZ', alpha: 0, beta: 88, gamma: 0 });
    await h.page.evaluate(() => {
      const rows = [...document.querySelectorAll('.controls .lil-controller.lil-number')];
      const row = rows.find((r) => /beta/.test(r.querySelector('.lil-name').textContent));
      row.querySelector('.lil-slider').id = 'beta-slider';
    });
    await h.page.focus('#beta-slider');
    await h.page.keyboard.press('ArrowRight');
    await h.page.keyboard.press('ArrowRight');
    const s = await h.page.evaluate(() => ({ ...window.demo.state, hash: location.hash, lamp: document.querySelector('.lock-lamp').classList.contains('locked') }));
    expect(s.beta).toBe(90);
    expect(s.dof).toBe(2);
    expect(s.lamp).toBe(true);
    expect(s.hash).toMatch(/beta=90/);
    expect(s.hash).not.toMatch(/dof=/);
  });

  it('restores a locked pose from the URL hash', async () => {
    const p = await openDemo('gimbal-lock', { hash: 'alpha=12&beta=-90&gamma=34&order=ZXY', width: 800, height: 600 });
    const s = await p.page.evaluate(() => ({ ...window.demo.state, lamp: document.querySelector('.lock-lamp').classList.contains('locked'), dofShown: document.querySelector('.controls .lil-controller.lil-disabled input').value }));
    expect(s).toMatchObject({ alpha: 12, beta: -90, gamma: 34, order: 'ZXY', dof: 2, lamp: true });
    expect(s.dofShown).toBe('2');
    expect(p.problems).toEqual([]);
    await p.close();
  });

  it('"show me" sweeps alpha, then gamma, at β = 90°, and ends where it started', async () => {
    await pose({ order: 'YXZ', alpha: 10, beta: 30, gamma: -20 });
    // Every frame of the animation is sampled in the page, so no phase can fall between samples.
    await h.page.evaluate(() => {
      const samples = (window.__samples = []);
      let started = false;
      const sample = () => {
        const anim = window.demo.animation();
        if (anim) {
          started = true;
          samples.push({ anim: { phase: anim.phase }, s: { ...window.demo.state } });
        }
        if (anim || !started) requestAnimationFrame(sample);
        else window.__samplesDone = true;
      };
      requestAnimationFrame(sample);
    });
    await h.page.focus('[data-action="show-me"]');
    await h.page.keyboard.press('Enter');
    await until(h.page, () => window.__samplesDone === true);
    const seen = { beta: false, alpha: false, gamma: false };
    for (const a of await h.page.evaluate(() => window.__samples)) {
      if (a.anim.phase === 'beta') seen.beta = true;
      if (a.anim.phase === 'alpha' && Math.abs(a.s.alpha - 10) > 5) {
        seen.alpha = true;
        expect(a.s.beta).toBe(90);
        expect(a.s.gamma).toBe(-20);
      }
      if (a.anim.phase === 'gamma' && Math.abs(a.s.gamma + 20) > 5) {
        seen.gamma = true;
        expect(a.s.alpha).toBe(10);
      }
    }
    expect(seen).toEqual({ beta: true, alpha: true, gamma: true });
    const s = await h.page.evaluate(() => ({ ...window.demo.state, hash: location.hash }));
    expect(s).toMatchObject({ alpha: 10, beta: 90, gamma: -20, dof: 2 });
    expect(s.hash).toMatch(/beta=90/);
    expect(h.problems).toEqual([]);
  });

  it('"quaternion path" reaches the target (90° about ω1 × ω2) along a great circle; the Euler path is longer', async () => {
    const [a, b, g] = [20, 90, 15];
    await pose({ order: 'YXZ', alpha: a, beta: b, gamma: g });
    await h.page.click('[data-action="quaternion-path"]');
    await until(h.page, () => !window.demo.animation());
    const r = await h.page.evaluate(() => ({
      airplane: Array.from(window.demo.airplane.worldMatrix),
      scale: window.demo.airplane.scale[0],
      euler: window.demo.paths.euler.points.map((p) => Array.from(p)),
      quat: window.demo.paths.quaternion.points.map((p) => Array.from(p)),
      visible: [window.demo.paths.euler.mesh.visible, window.demo.paths.quaternion.mesh.visible],
    }));
    const R0 = mul(mul(Ry(a * DEG), Rx(b * DEG)), Rz(g * DEG));
    const w0 = UNIT.y;
    const w1 = apply(Ry(a * DEG), UNIT.x);
    const n = [w0[1] * w1[2] - w0[2] * w1[1], w0[2] * w1[0] - w0[0] * w1[2], w0[0] * w1[1] - w0[1] * w1[0]];
    const target = mul(axisAngle(n, 90 * DEG), R0);
    // the final angles are rounded to 0.01°, so allow ~3e-4
    expect(maxDiff(rot3(r.airplane, r.scale), target)).toBeLessThan(1e-3);
    expect(r.visible).toEqual([true, true]);
    const len = (pts) => pts.slice(1).reduce((s, p, i) => s + Math.hypot(p[0] - pts[i][0], p[1] - pts[i][1], p[2] - pts[i][2]), 0);
    const radius = Math.hypot(...r.quat[0]);
    // slerp turns the nose by 90° about n, which is perpendicular to the nose here: a quarter circle
    expect(len(r.quat) / (radius * Math.PI / 2)).toBeCloseTo(1, 2);
    expect(len(r.euler)).toBeGreaterThan(1.2 * len(r.quat));
    const endGap = Math.hypot(...r.euler.at(-1).map((v, i) => v - r.quat.at(-1)[i]));
    expect(endGap).toBeLessThan(1e-6 * radius + 1e-9 + 1e-3);
    // Moving a slider clears the drawing.
    await pose({ alpha: 0 });
    expect(await h.page.evaluate(() => window.demo.paths.euler.mesh.visible)).toBe(false);
    expect(h.problems).toEqual([]);
  });

  it('speaks Chinese after the toggle, lamp included', async () => {
    await pose({ beta: 90 });
    await h.page.click('button.lang');
    const zh = await h.page.evaluate(() => ({ lamp: document.querySelector('.lock-lamp').textContent, explain: document.querySelector('.explain').textContent }));
    expect(zh.lamp).toMatch(/[\u4e00-\u9fff]/);
    expect(zh.explain).toMatch(/雅可比/);
    await h.page.click('button.lang');
    await h.page.evaluate(() => localStorage.removeItem('gyrogl.lang'));
    expect(h.problems).toEqual([]);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('gimbal-lock', () => h);
