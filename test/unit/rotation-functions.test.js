// swingTwist, quatMean, alignVectors and randomQuat (docs/rotations.md) against closed forms
// built in the test (products of axis-angle quaternions, matrices of rotated vectors) and
// against the distribution of the rotation angle; errors, aliasing and notification.
// (The scipy comparisons are in rotation-scipy.test.js.)
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { Quat, swingTwist, quatMean, alignVectors, randomQuat } from '../../src/math/index.js';
import { property } from '../property.js';
import {
  unit,
  dot3,
  cross3,
  rotate,
  rotDist,
  angleOf,
  hamilton,
  axisAngleQuat,
  rng,
  vecArb,
  axisArb,
  quatArb,
} from './rotation-oracles.js';

const RUNS = { numRuns: 500 };
/** A unit vector perpendicular to the unit u (from a helper vector v not parallel to it). */
const perpendicular = (u, v) => unit(cross3(u, v));

describe('swingTwist (docs/rotations.md#swing-twist)', () => {
  it('recovers a swing ⟂ axis and a twist about it from their product (angles in (−π, π))', () => {
    property(
      fc.property(
        axisArb(),
        axisArb(),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (axis, helper, swingAngle, twistAngle, len) => {
          fc.pre(Math.hypot(...cross3(axis, helper)) > 1e-3);
          const swing0 = axisAngleQuat(perpendicular(axis, helper), swingAngle);
          const twist0 = axisAngleQuat(axis, twistAngle);
          const q = hamilton(swing0, twist0);
          const swing = new Quat();
          const twist = new Quat();
          expect(
            swingTwist(
              q,
              axis.map((c) => c * len),
              swing,
              twist,
            ),
          ).toBeUndefined();
          expect(rotDist(twist, twist0)).toBeLessThan(1e-12);
          expect(rotDist(swing, swing0)).toBeLessThan(1e-12);
          expect(twist[3]).toBeGreaterThanOrEqual(0);
          expect(Math.abs(dot3(swing, axis))).toBeLessThan(1e-12); // swing axis ⟂ axis
          expect(Math.abs(dot3(cross3(twist, axis), cross3(twist, axis)))).toBeLessThan(1e-24); // twist ∥ axis
          expect(rotDist(hamilton(swing, twist), q)).toBeLessThan(1e-12);
        },
      ),
      RUNS,
    );
  });

  it('any rotation: q = swing·twist with the two properties', () => {
    property(
      fc.property(quatArb(), vecArb(), (q, axis) => {
        const swing = [0, 0, 0, 0];
        const twist = [0, 0, 0, 0];
        swingTwist(q, axis, swing, twist);
        expect(rotDist(hamilton(swing, twist), q)).toBeLessThan(1e-12);
        expect(Math.abs(dot3(swing, unit(axis)))).toBeLessThan(1e-12);
        expect(Math.hypot(...cross3(twist, unit(axis)))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('degenerate (a half turn about an axis ⟂ axis): twist = identity, swing = q', () => {
    const q = axisAngleQuat([1, 0, 0], Math.PI).map((c) => (Math.abs(c) < 1e-16 ? 0 : c));
    const swing = new Quat();
    const twist = new Quat();
    swingTwist(q, [0, 0, 5], swing, twist);
    expect([...twist]).toEqual([0, 0, 0, 1]);
    expect([...swing]).toEqual(q);
  });

  it('alias (q as swingOut or twistOut), notifications, errors', () => {
    const q0 = unit([0.3, -0.2, 0.5, 0.8]);
    const s0 = new Quat();
    const t0 = new Quat();
    swingTwist(q0, [0, 1, 0], s0, t0);
    const a = new Quat(...q0);
    const t = new Quat();
    swingTwist(a, [0, 1, 0], a, t);
    expect([...a]).toEqual([...s0]);
    expect([...t]).toEqual([...t0]);
    const b = new Quat(...q0);
    const s = new Quat();
    swingTwist(b, [0, 1, 0], s, b);
    expect([...b]).toEqual([...t0]);
    expect([...s]).toEqual([...s0]);
    const seen = [];
    s.onChange = () => seen.push('swing');
    t.onChange = () => seen.push('twist');
    swingTwist(q0, [0, 1, 0], s, t);
    expect(seen).toEqual(['swing', 'twist']);
    expect(() => swingTwist(q0, [0, 0, 0], s, t)).toThrow(/swingTwist: axis is \(0, 0, 0\)/);
    expect(() => swingTwist([0, NaN, 0, 1], [0, 0, 1], s, t)).toThrow(/swingTwist: q\[1\] is NaN/);
    expect(() => swingTwist([0, 0, 0, 0], [0, 0, 1], s, t)).toThrow(/swingTwist: q is the zero quaternion/);
    expect(() => swingTwist(q0, [0, 0, 1], s, s)).toThrow(/swingTwist: swingOut and twistOut are the same/);
  });
});

describe('quatMean (docs/rotations.md#mean)', () => {
  it('of one rotation is itself; of q and −q too; of rotations symmetric about c is c', () => {
    property(
      fc.property(quatArb(), axisArb(), fc.double({ min: 0, max: 1.5, noNaN: true }), (c, u, t) => {
        expect(rotDist(quatMean([0, 0, 0, 0], [c]), c)).toBeLessThan(1e-12);
        expect(rotDist(quatMean([0, 0, 0, 0], [c, c.map((v) => -v)]), c)).toBeLessThan(1e-12);
        // c·exp(±t u): symmetric about c, so the mean is c (eigenvector by symmetry)
        const plus = hamilton(c, axisAngleQuat(u, t));
        const minus = hamilton(c, axisAngleQuat(u, -t)).map((v) => -v);
        expect(rotDist(quatMean([0, 0, 0, 0], [plus, minus]), c)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('maximises Σ w (q · qᵢ)² (no other unit quaternion does better) and has w >= 0', () => {
    const r = rng(11);
    for (let k = 0; k < 50; k++) {
      const qs = Array.from({ length: 2 + (k % 7) }, () =>
        unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]),
      );
      const ws = qs.map(() => r() * 2);
      const m = quatMean(new Quat(), qs, ws);
      expect(m[3]).toBeGreaterThanOrEqual(0);
      const score = (q) =>
        qs.reduce(
          (s, qi, i) => s + ws[i] * (q[0] * qi[0] + q[1] * qi[1] + q[2] * qi[2] + q[3] * qi[3]) ** 2,
          0,
        );
      const best = score(m);
      for (let j = 0; j < 200; j++) {
        expect(score(unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]))).toBeLessThanOrEqual(best + 1e-12);
      }
      // and every small step away from it scores lower (a maximum, not a saddle)
      for (let j = 0; j < 20; j++) {
        const step = unit(m.map((c) => c + 1e-4 * (r() - 0.5)));
        expect(score(step)).toBeLessThanOrEqual(best + 1e-15);
      }
    }
  });

  it('weights: zero weight ignores a rotation; lengths are ignored; out may be an input', () => {
    const a = axisAngleQuat([0, 0, 1], 0.2);
    const b = axisAngleQuat([0, 0, 1], 0.6);
    expect(
      rotDist(quatMean([0, 0, 0, 0], [a, b, [1, 0, 0, 0]], [1, 1, 0]), axisAngleQuat([0, 0, 1], 0.4)),
    ).toBeLessThan(1e-12);
    expect(
      rotDist(
        quatMean([0, 0, 0, 0], [a.map((c) => c * 1e200), b.map((c) => c * 1e-200)]),
        axisAngleQuat([0, 0, 1], 0.4),
      ),
    ).toBeLessThan(1e-12);
    const A = new Quat(...a);
    const seen = [];
    A.onChange = () => seen.push([...A]);
    expect(quatMean(A, [A, b])).toBe(A);
    expect(rotDist(A, axisAngleQuat([0, 0, 1], 0.4))).toBeLessThan(1e-12);
    expect(seen).toEqual([[...A]]);
  });

  it('errors name the argument and the index', () => {
    const q = [0, 0, 0, 1];
    expect(() => quatMean([], [])).toThrow(/quatMean: quats is .*expected an array of at least one/);
    expect(() => quatMean([], [q, [0, 0, Infinity, 1]])).toThrow(/quatMean: quats\[1\]\[2\] is Infinity/);
    expect(() => quatMean([], [q, [0, 0, 0, 0]])).toThrow(/quatMean: quats\[1\] is the zero quaternion/);
    expect(() => quatMean([], [q, q], [1])).toThrow(/quatMean: weights has 1 entries; expected 2/);
    expect(() => quatMean([], [q, q], [1, -1])).toThrow(/quatMean: weights\[1\] is -1/);
    expect(() => quatMean([], [q, q], [0, 0])).toThrow(/quatMean: the weights are all 0/);
  });
});

describe('alignVectors (docs/rotations.md#align-vectors)', () => {
  it('exact data: recovers R (a = R b) with residual ~0', () => {
    property(
      fc.property(quatArb(), fc.array(vecArb(), { minLength: 2, maxLength: 12 }), (q, bs) => {
        // two independent directions at least
        fc.pre(bs.some((b) => Math.hypot(...cross3(unit(b), unit(bs[0]))) > 0.1));
        const as = bs.map((b) => rotate(q, b));
        const out = new Quat();
        const res = alignVectors(out, as, bs);
        expect(rotDist(out, q)).toBeLessThan(1e-9);
        expect(res).toBeLessThan(1e-9);
        expect(out[3]).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
  });

  it('noisy data: no rotation has a smaller weighted residual, and the residual is √Σ w‖a − R b‖²', () => {
    const r = rng(12);
    const resid = (q, as, bs, ws) =>
      Math.sqrt(
        as.reduce((s, a, i) => s + ws[i] * rotate(q, bs[i]).reduce((t, c, j) => t + (a[j] - c) ** 2, 0), 0),
      );
    for (let k = 0; k < 40; k++) {
      const q = unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]);
      const bs = Array.from({ length: 3 + (k % 6) }, () => [r() * 4 - 2, r() * 4 - 2, r() * 4 - 2]);
      const as = bs.map((b) => rotate(q, b).map((c) => c + (r() - 0.5) * 0.3));
      const ws = bs.map(() => 0.1 + r());
      const out = new Quat();
      const res = alignVectors(out, as, bs, ws);
      expect(Math.abs(res - resid(out, as, bs, ws))).toBeLessThan(1e-12);
      for (let j = 0; j < 50; j++) {
        const nearby = unit(out.map((c) => c + 0.02 * (r() - 0.5)));
        expect(resid(nearby, as, bs, ws)).toBeGreaterThanOrEqual(res - 1e-12);
      }
    }
  });

  it('one pair: the shortest arc from b to a; residual | |a| − |b| |', () => {
    property(
      fc.property(vecArb(), vecArb(), (a, b) => {
        const out = [0, 0, 0, 0];
        const res = alignVectors(out, [a], [b]);
        expect(rotDist(out, new Quat().fromUnitVectors(b, a))).toBe(0);
        expect(Math.abs(res - Math.abs(Math.hypot(...a) - Math.hypot(...b)))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('notifies a Quat once; errors name the argument and the index', () => {
    const q = new Quat();
    const seen = [];
    q.onChange = () => seen.push(1);
    alignVectors(
      q,
      [
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [0, 1, 0],
        [-1, 0, 0],
      ],
    );
    expect(seen).toHaveLength(1);
    expect(rotDist(q, axisAngleQuat([0, 0, 1], -Math.PI / 2))).toBeLessThan(1e-12);
    const v = [
      [1, 0, 0],
      [0, 1, 0],
    ];
    expect(() => alignVectors(q, [], [])).toThrow(/alignVectors: a is .*at least one/);
    expect(() => alignVectors(q, v, [[1, 0, 0]])).toThrow(/alignVectors: b has 1 vectors; expected 2/);
    expect(() =>
      alignVectors(q, v, [
        [1, 0, 0],
        [0, NaN, 0],
      ]),
    ).toThrow(/alignVectors: b\[1\]\[1\] is NaN/);
    expect(() =>
      alignVectors(
        q,
        [
          [0, 0, 0],
          [0, 1, 0],
        ],
        v,
      ),
    ).toThrow(/alignVectors: a\[0\] is \(0, 0, 0\)/);
    expect(() => alignVectors(q, v, v, [1, -2])).toThrow(/alignVectors: weights\[1\] is -2/);
    expect(() => alignVectors(q, v, v, [1])).toThrow(/alignVectors: weights has 1 entries/);
  });
});

describe('randomQuat (docs/rotations.md#random-rotations)', () => {
  // The angle θ of a uniform random rotation has the density (1 − cos θ)/π on [0, π], so
  // the CDF F(θ) = (θ − sin θ)/π; the Kolmogorov–Smirnov statistic D = sup |F_n − F|.
  const F = (t) => (t - Math.sin(t)) / Math.PI;
  function ksStatistic(random, n) {
    const angles = [];
    const q = [0, 0, 0, 0];
    for (let i = 0; i < n; i++) {
      randomQuat(q, random);
      angles.push(angleOf(q));
    }
    angles.sort((a, b) => a - b);
    let d = 0;
    for (let i = 0; i < n; i++)
      d = Math.max(d, Math.abs(F(angles[i]) - i / n), Math.abs(F(angles[i]) - (i + 1) / n));
    return d;
  }
  // critical value at α = 0.001: 1.95/√n
  const N = 20000;
  const critical = 1.95 / Math.sqrt(N);

  it('passes a KS test of the angle distribution with a fixed seed', () => {
    expect(ksStatistic(rng(20261217), N)).toBeLessThan(critical);
  });

  it('passes it with a fresh seed (printed on failure)', () => {
    const seed = globalThis.crypto.getRandomValues(new Uint32Array(1))[0];
    expect(ksStatistic(rng(seed), N), `KS test failed; re-run with rng(${seed})`).toBeLessThan(critical);
  });

  it('the KS test can fail: a non-uniform generator (uniform angle) is rejected', () => {
    const r = rng(5);
    const skewed = () => {
      const u = [r(), r(), r()];
      const q = axisAngleQuat(unit([u[1] - 0.5, u[2] - 0.5, r() - 0.5]), u[0] * Math.PI);
      return q;
    };
    const angles = Array.from({ length: N }, () => angleOf(skewed())).sort((a, b) => a - b);
    let d = 0;
    for (let i = 0; i < N; i++) d = Math.max(d, Math.abs(F(angles[i]) - i / N));
    expect(d).toBeGreaterThan(critical);
  });

  it('unit, uses only random() (3 calls), notifies, and checks what random() returns', () => {
    let calls = 0;
    const r = rng(9);
    const counted = () => (calls++, r());
    const q = new Quat();
    let notified = 0;
    q.onChange = () => notified++;
    expect(randomQuat(q, counted)).toBe(q);
    expect(calls).toBe(3);
    expect(notified).toBe(1);
    expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
    // the same seed, the same rotation
    expect(randomQuat([0, 0, 0, 0], rng(4))).toEqual(randomQuat([0, 0, 0, 0], rng(4)));
    expect(Math.hypot(...randomQuat([0, 0, 0, 0]))).toBeCloseTo(1, 15);
    expect(() => randomQuat(q, () => 1.5)).toThrow(/randomQuat: random\(\) returned 1.5 \(call 1 of 3\)/);
    let k = 0;
    expect(() => randomQuat(q, () => (k++ === 1 ? NaN : 0.5))).toThrow(/returned NaN \(call 2 of 3\)/);
  });
});
