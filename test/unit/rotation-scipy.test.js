// The rotation toolkit against scipy.spatial.transform: reference values computed by
// scripts/make-scipy-fixtures.py (seeded) and committed in test/fixtures/scipy/, so no Python
// is needed here. Tolerances: 1e-12 for rotation vectors, angles and Slerp; 1e-9 for the mean,
// alignVectors and RotationSpline (1e-7 rad/s for its angular velocity).
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Quat, Slerp, RotationSpline, quatMean, alignVectors } from '../../src/math/index.js';
import { rotDist } from './rotation-oracles.js';

const F = JSON.parse(readFileSync(new URL('../fixtures/scipy/rotations.json', import.meta.url), 'utf8'));
const maxDiff = (a, b) => Math.max(...Array.from(b, (v, i) => Math.abs(a[i] - v)));

describe(`scipy ${F.scipy} reference values`, () => {
  it('were made by scipy 1.17 from a fixed seed', () => {
    expect(F.scipy).toMatch(/^1\.17\./);
    expect(F.seed).toBeTypeOf('number');
  });

  it('toRotationVector = as_rotvec (1e-12), for q and −q, tiny angles and angles near π', () => {
    const { quats, rotvecs } = F.rotationVectors;
    expect(quats.length).toBeGreaterThan(200);
    let worst = 0;
    quats.forEach((q, i) => {
      worst = Math.max(worst, maxDiff(new Quat(...q).toRotationVector([0, 0, 0]), rotvecs[i]));
    });
    expect(worst).toBeLessThan(1e-12);
  });

  it('fromRotationVector = from_rotvec (1e-12)', () => {
    const { rotvecs, quats } = F.rotationVectors.fromRotvec;
    let worst = 0;
    rotvecs.forEach((v, i) => {
      worst = Math.max(worst, rotDist(new Quat().fromRotationVector(v), quats[i]));
    });
    expect(worst).toBeLessThan(1e-12);
  });

  it('angleTo = (q⁻¹ p).magnitude() (1e-12), tiny angles included', () => {
    const { p, q, angle } = F.angles;
    let worst = 0;
    p.forEach((pi, i) => {
      worst = Math.max(worst, Math.abs(new Quat(...pi).angleTo(q[i]) - angle[i]));
    });
    expect(worst).toBeLessThan(1e-12);
    expect(Math.min(...angle)).toBeLessThan(1e-8);
  });

  it('Slerp.at = Slerp(times, rotations)(t) (1e-12), at the keys and between', () => {
    let worst = 0;
    for (const c of F.slerp) {
      const s = new Slerp(c.times, c.quats);
      c.t.forEach((t, i) => {
        worst = Math.max(worst, rotDist(s.at(t, new Quat()), c.out[i]));
      });
    }
    expect(worst).toBeLessThan(1e-12);
  });

  it('quatMean = Rotation.mean(weights) (1e-9)', () => {
    let worst = 0;
    for (const c of F.mean)
      worst = Math.max(worst, rotDist(quatMean(new Quat(), c.quats, c.weights ?? undefined), c.mean));
    expect(worst).toBeLessThan(1e-9);
  });

  it('alignVectors = Rotation.align_vectors(a, b, weights) (1e-9), rssd too', () => {
    let worst = 0;
    let worstRssd = 0;
    for (const c of F.alignVectors) {
      const q = new Quat();
      const rssd = alignVectors(q, c.a, c.b, c.weights ?? undefined);
      worst = Math.max(worst, rotDist(q, c.quat));
      worstRssd = Math.max(worstRssd, Math.abs(rssd - c.rssd));
    }
    expect(worst).toBeLessThan(1e-9);
    expect(worstRssd).toBeLessThan(1e-9);
  });

  it('RotationSpline.at and angularVelocity = RotationSpline(t) and (t, 1) (1e-9, 1e-7 rad/s)', () => {
    let worst = 0;
    let worstRate = 0;
    for (const c of F.rotationSpline) {
      const s = new RotationSpline(c.times, c.quats);
      c.t.forEach((t, i) => {
        worst = Math.max(worst, rotDist(s.at(t, new Quat()), c.out[i]));
        worstRate = Math.max(worstRate, maxDiff(s.angularVelocity(t, [0, 0, 0]), c.angularVelocity[i]));
      });
    }
    expect(worst).toBeLessThan(1e-9);
    expect(worstRate).toBeLessThan(1e-7);
  });
});
