// The exp-map page (docs/rotations.md#rotation-vectors, #integrate): the airplane's quaternion
// is (u sin(θ/2), cos(θ/2)) for v = θu; ±π·u give the same airplane; the integrated path is the
// closed form exp(ωt/2)·q0 at its end, stays in the ball of radius π, and jumps across it as
// often as the turned angle passes π + 2πk. Oracles: closed forms and the Hamilton product here.
import { describe, it, expect } from 'vitest';
import { everyDemoPage } from './setup/every-page.js';
import { openDemo, expectDrawnWithNotes, seededRandom, expectSameRotation, useDemo, readAfterSet, expectCleanClose } from './setup/demo.js';
import { hamilton as mul } from '../oracles.js';

/** exp of the rotation vector v, written here: (v/θ · sin(θ/2), cos(θ/2)). */
function expOf(v) {
  const t = Math.hypot(...v);
  if (t === 0) return [0, 0, 0, 1];
  return [...v.map((c) => (c / t) * Math.sin(t / 2)), Math.cos(t / 2)];
}

const h = useDemo('exp-map');

const setAndRead = (p) =>
  readAfterSet(h, p, (d) => {
    return { q: d.quaternion, mesh: Array.from(d.mesh.quaternion), world: Array.from(d.mesh.worldMatrix), end: d.integrated, ghost: Array.from(d.ghost.quaternion), path: d.path, crossings: d.crossings };
  });

describe('exp-map page', () => {
  it('loads, draws, typesets and links the notes', async () => {
    await expectDrawnWithNotes(h, { formulas: 1, notes: ['rotation-vectors', 'integrate', 'demo-exp-map'] });
  });

  it('turns the airplane by exp(v) and integrates ω to the closed form', async () => {
    const rnd = seededRandom(31337);
    for (let k = 0; k < 12; k++) {
      const v = [0, 1, 2].map(() => Math.round((rnd() * 2 - 1) * 300) / 100);
      const w = [0, 1, 2].map(() => Math.round((rnd() * 6 - 3) * 10) / 10);
      const time = Math.round(rnd() * 200) * 0.05;
      const r = await setAndRead({ vx: v[0], vy: v[1], vz: v[2], wx: w[0], wy: w[1], wz: w[2], time });
      r.q.forEach((c, i) => expect(c).toBeCloseTo(expOf(v)[i], 12));
      expect(r.mesh).toEqual(r.q);
      const steps = Math.round(time / 0.05);
      expectSameRotation(r.end, mul(expOf(w.map((c) => c * steps * 0.05)), expOf(v)), 9);
      expect(r.ghost).toEqual(r.end);
      expect(r.path).toHaveLength(steps + 1);
      for (const p of r.path) expect(Math.hypot(...p)).toBeLessThanOrEqual(Math.PI + 1e-9);
      // each point of the path is the rotation vector of the rotation at that step
      const i = Math.floor(steps / 2);
      expectSameRotation(expOf(r.path[i]), mul(expOf(w.map((c) => c * i * 0.05)), expOf(v)), 9);
    }
  });

  it('π·u and −π·u are the same airplane; the path jumps across the ball', async () => {
    const a = await setAndRead({ vx: Math.PI, vy: 0, vz: 0 });
    const b = await setAndRead({ vx: -Math.PI });
    for (let i = 0; i < 16; i++) expect(b.world[i]).toBeCloseTo(a.world[i], 12);
    // from the identity, ω = (0, 1, 0) for 10 s turns 10 rad: past π at 3.14 s and at 9.42 s
    const r = await setAndRead({ vx: 0, vy: 0, vz: 0, wx: 0, wy: 1, wz: 0, time: 10 });
    expect(r.crossings).toBe(2);
    const none = await setAndRead({ time: 3 });
    expect(none.crossings).toBe(0);
    const jump = await setAndRead({ time: 3.2 });
    expect(jump.crossings).toBe(1);
    // just before and just after: near +π·y and near −π·y
    expect(jump.path[62][1]).toBeGreaterThan(3);
    expect(jump.path[63][1]).toBeLessThan(-3);
    expect(await h.page.$eval('[data-readout="crossings"] .value', (n) => n.textContent)).toMatch(/opposite/);
    expect(h.problems).toEqual([]);
  });

  it('restores from the URL hash and speaks Chinese', async () => {
    const p = await openDemo('exp-map', { hash: 'vx=0.5&vy=-1&vz=2&wx=1&wy=0&wz=0&time=2', width: 800, height: 600 });
    const r = await p.page.evaluate(() => ({ s: { ...window.demo.state }, q: window.demo.quaternion }));
    expect(r.s).toMatchObject({ vx: 0.5, vy: -1, vz: 2, wx: 1, wy: 0, wz: 0, time: 2 });
    r.q.forEach((c, i) => expect(c).toBeCloseTo(expOf([0.5, -1, 2])[i], 12));
    await p.page.click('button.lang');
    expect(await p.page.$eval('.explain', (n) => n.textContent)).toMatch(/球面/);
    await expectCleanClose(p);
  });
});

// What every demo page does, on this file's page.
everyDemoPage('exp-map', () => h);
