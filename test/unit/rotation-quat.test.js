// The rotation toolkit's Quat methods (docs/rotations.md) against closed forms written in
// rotation-oracles.js: the quaternion's matrix, Rodrigues' formula, axis-angle quaternions
// and their Hamilton products. Each method: accuracy, aliasing, one notification, errors,
// and no NaN from finite input.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { Quat } from '../../src/math/Quat.js';
import { property } from '../property.js';
import {
  unit,
  dot3,
  cross3,
  dist3,
  rotate,
  matrixOf,
  rodrigues,
  matDiff,
  rotDist,
  angleOf,
  hamilton,
  axisAngleQuat,
  rng,
  vecArb,
  axisArb,
  quatArb,
  anyFinite,
} from './rotation-oracles.js';

const RUNS = { numRuns: 1000 };
const vecOfLength = (u, l) => u.map((c) => c * l);

/** Calls f(q) and returns the values seen by q.onChange. */
function notifications(q, f) {
  const seen = [];
  q.onChange = () => seen.push([...q]);
  f(q);
  return seen;
}

describe('Quat.fromUnitVectors (docs/rotations.md#shortest-arc)', () => {
  it('stays unit when the nearly opposite target has subnormal components', () => {
    // Found by the property below: b̂ − (−â) is ~1e-321, so |â × h| is subnormal.
    const a = [0, -0.0010000000000000002, 0];
    const b = [5e-324, 0.0016822407552994506, 5e-324];
    const q = new Quat().fromUnitVectors(a, b);
    expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
    expect(dist3(rotate(q, unit(a)), unit(b))).toBeLessThan(1e-12);
  });

  it('maps from onto to (matrix oracle), on the shortest arc, for any lengths', () => {
    property(
      fc.property(vecArb(), vecArb(), (a, b) => {
        const q = new Quat().fromUnitVectors(a, b);
        expect(q.fromUnitVectors(a, b)).toBe(q);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
        expect(dist3(rotate(q, unit(a)), unit(b))).toBeLessThan(1e-12);
        // shortest arc: the axis is perpendicular to both, the angle is the angle between them
        const ua = unit(a);
        const ub = unit(b);
        const between = Math.atan2(Math.hypot(...cross3(ua, ub)), dot3(ua, ub));
        expect(Math.abs(angleOf(q) - between)).toBeLessThan(1e-12);
        expect(Math.abs(dot3(q, ua))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(q, ub))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('nearly opposite (|b + a| from 1e-16 to 1e-9): maps a onto b within 1e-12, where three.js errs', () => {
    const r = rng(7);
    let worst = 0;
    let threeWorst = 0;
    const three = new THREE.Quaternion();
    for (let i = 0; i < 20000; i++) {
      const a = unit([r() - 0.5, r() - 0.5, r() - 0.5]);
      const p = unit([r() - 0.5, r() - 0.5, r() - 0.5]);
      const e = 10 ** (-9 - 7 * r());
      const b = unit(a.map((c, j) => -c + e * p[j]));
      const q = new Quat().fromUnitVectors(a, b);
      worst = Math.max(worst, dist3(rotate(q, a), b));
      three.setFromUnitVectors(new THREE.Vector3(...a), new THREE.Vector3(...b));
      threeWorst = Math.max(threeWorst, dist3(rotate(three.toArray(), a), b));
    }
    expect(worst).toBeLessThan(1e-12);
    // the test can tell: the textbook (a × b, 1 + a · b) form fails it
    expect(threeWorst).toBeGreaterThan(1e-10);
  });

  it('b within 1e-15 of ±a: q within 1e-15 of the exact answer', () => {
    // The exact shortest arc from a to b = ±a + e (|e| ≤ 1e-15) is within 1e-15 of the
    // identity (b ≈ a) or of a half turn (n, 0) about an axis n ⟂ a and b (b ≈ −a), so the
    // quaternion itself is measured, without the rounding of a matrix product.
    const r = rng(8);
    for (let i = 0; i < 5000; i++) {
      const a = unit([r() - 0.5, r() - 0.5, r() - 0.5]);
      const p = unit([r() - 0.5, r() - 0.5, r() - 0.5]);
      const sign = i % 2 ? 1 : -1;
      const k = i % 4 < 2 ? 1 : 0.1 + 10 * r(); // also ±a scaled, exactly parallel
      const e = i % 8 < 4 ? 1e-15 * r() : 0;
      const b = a.map((c, j) => sign * k * (c + e * p[j]));
      const q = new Quat().fromUnitVectors(a, b);
      if (sign > 0) {
        expect(Math.hypot(q[0], q[1], q[2])).toBeLessThan(1e-15);
      } else {
        expect(Math.abs(q[3])).toBeLessThan(1e-15);
        expect(Math.abs(dot3(q, a))).toBeLessThan(1e-15);
        expect(Math.abs(dot3(q, unit(b)))).toBeLessThan(1e-15);
      }
      // and through the matrix (whose own rounding is a few 1e-16)
      expect(dist3(rotate(q, a), unit(b))).toBeLessThan(3e-15);
    }
  });

  it('parallel gives the identity exactly; opposite a documented half turn ⟂ from', () => {
    property(
      fc.property(
        axisArb().map((v) => v.map((c) => (Math.abs(c) < 1e-300 ? 0 : c))),
        fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        (u, l) => {
          // the same normalised vector (a power-of-two length): exactly the identity
          const scale = 2 ** Math.round(Math.log2(l));
          expect([...new Quat().fromUnitVectors(u, vecOfLength(u, scale))]).toEqual([0, 0, 0, 1]);
          // any length: the identity to rounding
          expect(rotDist(new Quat().fromUnitVectors(u, vecOfLength(u, l)), [0, 0, 0, 1])).toBeLessThan(1e-15);
          const o = new Quat().fromUnitVectors(u, vecOfLength(u, -2));
          expect(Math.abs(o[3])).toBeLessThan(1e-15);
          // through the rotation oracle, whose own rounding is a few 1e-16 (as above)
          expect(
            dist3(
              rotate(o, u),
              u.map((c) => -c),
            ),
          ).toBeLessThan(3e-15);
        },
      ),
      RUNS,
    );
    // the axis: normalize(from × e), e the coordinate axis of from's smallest |component|
    expect(new Quat().fromUnitVectors([0, 0, 1], [0, 0, -1])).toEqualRotation([0, 1, 0, 0], 1e-15);
    expect(new Quat().fromUnitVectors([1, 0, 0], [-3, 0, 0])).toEqualRotation([0, 0, 1, 0], 1e-15);
    expect(new Quat().fromUnitVectors([0, 2, 0], [0, -1, 0])).toEqualRotation([0, 0, -1, 0], 1e-15);
    expect(new Quat().fromUnitVectors([3, 1, 2], [-6, -2, -4])).toEqualRotation(
      [-2, 0, 3, 0].map((c) => c / Math.sqrt(13)),
      1e-15,
    );
  });

  it('huge and subnormal lengths (1e300, 1e-300, 5e-324) give the same rotation', () => {
    const want = new Quat().fromUnitVectors([1, 2, 3], [-2, 1, 0.5]);
    for (const s of [1e300, 1e-300, 1e-320]) {
      expect(rotDist(new Quat().fromUnitVectors([s, 2 * s, 3 * s], [-2, 1, 0.5]), want)).toBeLessThan(1e-15);
    }
    expect(
      rotDist(
        new Quat().fromUnitVectors([5e-324, 0, 0], [0, 1e300, 0]),
        axisAngleQuat([0, 0, 1], Math.PI / 2),
      ),
    ).toBeLessThan(1e-15);
  });

  it('is alias-safe (the receiver holds from) and notifies once', () => {
    const q = new Quat(1, 2, 3, 4);
    const want = new Quat().fromUnitVectors([1, 2, 3], [0, 1, 0]);
    expect([...q.fromUnitVectors(q, [0, 1, 0])]).toEqual([...want]);
    expect(notifications(new Quat(), (p) => p.fromUnitVectors([1, 0, 0], [0, 1, 0]))).toHaveLength(1);
  });

  it('throws a RangeError naming the argument and the index', () => {
    const q = new Quat();
    expect(() => q.fromUnitVectors([0, 0, 0], [1, 0, 0])).toThrow(
      /Quat\.fromUnitVectors: from is \(0, 0, 0\)/,
    );
    expect(() => q.fromUnitVectors([1, 0, 0], [0, NaN, 0])).toThrow(/Quat\.fromUnitVectors: to\[1\] is NaN/);
    expect(() => q.fromUnitVectors([1, 0, Infinity], [0, 1, 0])).toThrow(RangeError);
  });
});

describe('Quat.angleTo (docs/rotations.md#angle-between)', () => {
  it('is the angle θ of the rotation between them, in [0, π], sign-blind, accurate near 0', () => {
    property(
      fc.property(quatArb(), axisArb(), fc.double({ min: 0, max: Math.PI, noNaN: true }), (p, u, theta) => {
        const q = hamilton(p, axisAngleQuat(u, theta));
        const P = new Quat(...p);
        expect(Math.abs(P.angleTo(q) - theta)).toBeLessThan(1e-12);
        expect(Math.abs(P.angleTo(q.map((c) => -c)) - theta)).toBeLessThan(1e-12);
        expect(Math.abs(new Quat(...q).angleTo(p) - theta)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
    // relative accuracy for tiny angles, where 2·acos(|dot|) gives 0 or ~2e-8
    for (const theta of [1e-9, 1e-12, 1e-200]) {
      const q = new Quat().fromAxisAngle([0, 0, 1], theta);
      expect(Math.abs(new Quat().angleTo(q) / theta - 1)).toBeLessThan(1e-15);
    }
    const p = new Quat(0.5, 0.5, 0.5, 0.5);
    expect(p.angleTo(p)).toBe(0);
  });
});

describe('Quat.rotateTowards (docs/rotations.md#rotate-towards)', () => {
  it('turns by maxStep along the shortest arc, and stops at q', () => {
    property(
      fc.property(
        quatArb(),
        axisArb(),
        fc.double({ min: 1e-6, max: Math.PI, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (p, u, theta, f) => {
          const q = hamilton(p, axisAngleQuat(u, theta));
          const step = f * theta;
          const want = hamilton(p, axisAngleQuat(u, step));
          const P = new Quat(...p);
          expect(P.rotateTowards(q, step)).toBe(P);
          expect(rotDist(P, want)).toBeLessThan(1e-12);
          // q given with the other sign: the same shortest arc
          expect(
            rotDist(
              new Quat(...p).rotateTowards(
                q.map((c) => -c),
                step,
              ),
              want,
            ),
          ).toBeLessThan(1e-12);
          // far enough: exactly q
          expect([...new Quat(...p).rotateTowards(q, theta * 1.000001 + 1e-12)]).toEqual(q);
          expect([...new Quat(...p).rotateTowards(q, Infinity)]).toEqual(q);
        },
      ),
      RUNS,
    );
  });

  it('maxStep 0 keeps this; alias-safe; one notification; bad maxStep throws', () => {
    const p = new Quat().fromAxisAngle([1, 2, 3], 1);
    expect(rotDist(p.clone().rotateTowards([0, 0, 0, 1], 0), p)).toBeLessThan(1e-15);
    const s = p.clone();
    expect([...s.rotateTowards(s, 0.1)]).toEqual([...p]);
    expect(notifications(p.clone(), (q) => q.rotateTowards([0, 0, 0, 1], 0.1))).toHaveLength(1);
    expect(notifications(p.clone(), (q) => q.rotateTowards([0, 0, 0, 1], 10))).toHaveLength(1);
    expect(() => p.rotateTowards([0, 0, 0, 1], -1)).toThrow(/Quat\.rotateTowards: maxStep is -1/);
    expect(() => p.rotateTowards([0, 0, 0, 1], NaN)).toThrow(RangeError);
  });
});

describe('Quat.fromRotationVector / toRotationVector (docs/rotations.md#rotation-vectors)', () => {
  it('exp: the matrix is Rodrigues(v/|v|, |v|)', () => {
    property(
      fc.property(axisArb(), fc.double({ min: -20, max: 20, noNaN: true }), (u, theta) => {
        const q = new Quat().fromRotationVector(vecOfLength(u, theta));
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
        expect(matDiff(matrixOf(q), rodrigues(u, theta))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('exp near 0: the series, no division by ~0 (v = 0, 1e-10, 1e-300, subnormal)', () => {
    expect([...new Quat().fromRotationVector([0, 0, 0])]).toEqual([0, 0, 0, 1]);
    for (const s of [1e-3 * 0.999, 1e-5, 1e-10, 1e-300, 5e-324]) {
      const v = [s, -2 * s, 0.5 * s];
      const q = new Quat().fromRotationVector(v);
      const theta = Math.hypot(...v);
      const want = axisAngleQuat(unit(v), theta);
      for (let i = 0; i < 4; i++)
        expect(Math.abs(q[i] - want[i])).toBeLessThanOrEqual(1e-16 * Math.max(Math.abs(want[i]), 1e-300));
    }
  });

  it('log: θ·u with θ in [0, π], the same for q and −q', () => {
    property(
      fc.property(
        axisArb(),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        (u, theta, len) => {
          const q = axisAngleQuat(u, theta).map((c) => c * len);
          const want = theta <= Math.PI ? vecOfLength(u, theta) : vecOfLength(u, theta - 2 * Math.PI);
          const out = [9, 9, 9];
          expect(new Quat(...q).toRotationVector(out)).toBe(out);
          expect(dist3(out, want)).toBeLessThan(1e-12 * Math.max(1, theta));
          expect(Math.hypot(...out)).toBeLessThanOrEqual(Math.PI);
          const neg = new Quat(...q.map((c) => -c)).toRotationVector([0, 0, 0]);
          if (Math.abs(theta - Math.PI) > 1e-6)
            expect(dist3(neg, want)).toBeLessThan(1e-12 * Math.max(1, theta));
        },
      ),
      RUNS,
    );
  });

  it('log near 0 is relative-accurate; the identity gives (0, 0, 0); exact round trips', () => {
    expect(new Quat().toRotationVector([1, 1, 1])).toEqual([0, 0, 0]);
    for (const theta of [1e-4, 1e-9, 1e-200]) {
      const v = new Quat().fromAxisAngle([0, 3, 4], theta).toRotationVector([0, 0, 0]);
      expect(Math.abs(Math.hypot(...v) / theta - 1)).toBeLessThan(1e-15);
    }
    property(
      fc.property(axisArb(), fc.double({ min: 0, max: 3.14, noNaN: true }), (u, theta) => {
        const v = vecOfLength(u, theta);
        expect(dist3(new Quat().fromRotationVector(v).toRotationVector([0, 0, 0]), v)).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('huge and tiny quaternions; errors name the argument', () => {
    const q = new Quat().fromAxisAngle([1, 1, 0], 2);
    const want = q.toRotationVector([0, 0, 0]);
    for (const s of [1e300, 1e-300, 1e-306]) {
      expect(dist3(new Quat(...q.map((c) => c * s)).toRotationVector([0, 0, 0]), want)).toBeLessThan(1e-14);
    }
    expect(() => new Quat(0, 0, 0, 0).toRotationVector([0, 0, 0])).toThrow(
      /Quat\.toRotationVector: this is the zero quaternion/,
    );
    expect(() => new Quat(0, NaN, 0, 1).toRotationVector([0, 0, 0])).toThrow(/this\[1\] is NaN/);
    expect(() => new Quat().fromRotationVector([0, 0, Infinity])).toThrow(
      /Quat\.fromRotationVector: v\[2\] is Infinity/,
    );
    // a huge finite vector is a rotation too
    const big = new Quat().fromRotationVector([1e300, 1e300, 0]);
    expect(Math.abs(Math.hypot(...big) - 1)).toBeLessThan(1e-15);
  });

  it('alias: fromRotationVector(this) reads before it writes; one notification', () => {
    const q = new Quat(0.1, 0.2, 0.3, 0.4);
    expect(rotDist(q.fromRotationVector(q), new Quat().fromRotationVector([0.1, 0.2, 0.3]))).toBe(0);
    expect(notifications(new Quat(), (p) => p.fromRotationVector([1, 0, 0]))).toHaveLength(1);
    expect(notifications(new Quat(), (p) => p.toRotationVector([0, 0, 0]))).toHaveLength(0);
  });
});

describe('Quat.pow (docs/rotations.md#pow)', () => {
  it('(u, θ)^t is the rotation by tθ about u, θ in [0, π]; q and −q alike', () => {
    property(
      fc.property(
        axisArb(),
        fc.double({ min: 0, max: Math.PI, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (u, theta, t) => {
          const q = axisAngleQuat(u, theta);
          const want = axisAngleQuat(u, t * theta);
          expect(rotDist(new Quat(...q).pow(t), want)).toBeLessThan(1e-12);
          expect(rotDist(new Quat(...q.map((c) => -c)).pow(t), want)).toBeLessThan(1e-12);
        },
      ),
      RUNS,
    );
  });

  it('pow(0) = identity, pow(1) = q, pow(2) = q·q, pow(-1) = q⁻¹; alias; notifies once; errors', () => {
    property(
      fc.property(quatArb(), (q) => {
        expect(rotDist(new Quat(...q).pow(0), [0, 0, 0, 1])).toBe(0);
        expect(rotDist(new Quat(...q).pow(1), q)).toBeLessThan(1e-14);
        expect(rotDist(new Quat(...q).pow(2), hamilton(q, q))).toBeLessThan(1e-13);
        expect(rotDist(new Quat(...q).pow(-1), [-q[0], -q[1], -q[2], q[3]])).toBeLessThan(1e-14);
      }),
      RUNS,
    );
    expect(notifications(new Quat(0, 1, 0, 1), (p) => p.pow(0.5))).toHaveLength(1);
    expect(() => new Quat().pow(NaN)).toThrow(/Quat\.pow: t is NaN/);
    expect(() => new Quat(0, 0, 0, 0).pow(2)).toThrow(/Quat\.pow: this is the zero quaternion/);
  });
});

describe('Quat.integrate (docs/rotations.md#integrate)', () => {
  it("'world' is exp(ω dt)·q, 'body' is q·exp(ω dt) (axis-angle closed form)", () => {
    property(
      fc.property(quatArb(), vecArb(), fc.double({ min: -2, max: 2, noNaN: true }), (q, w, dt) => {
        const step = axisAngleQuat(unit(w), Math.hypot(...w) * dt);
        expect(rotDist(new Quat(...q).integrate(w, dt), hamilton(step, q))).toBeLessThan(1e-12);
        expect(rotDist(new Quat(...q).integrate(w, dt, 'world'), hamilton(step, q))).toBeLessThan(1e-12);
        expect(rotDist(new Quat(...q).integrate(w, dt, 'body'), hamilton(q, step))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('constant ω: 1 step of dt and 1,000 of dt/1000 agree within 1e-12', () => {
    const r = rng(3);
    for (let k = 0; k < 20; k++) {
      const q0 = unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]);
      const w = [r() * 8 - 4, r() * 8 - 4, r() * 8 - 4];
      for (const frame of ['world', 'body']) {
        const one = new Quat(...q0).integrate(w, 1.5, frame);
        const many = new Quat(...q0);
        for (let i = 0; i < 1000; i++) many.integrate(w, 1.5 / 1000, frame);
        expect(rotDist(one, many)).toBeLessThan(1e-12);
        expect(Math.abs(Math.hypot(...many) - 1)).toBeLessThan(1e-15);
      }
    }
  });

  it('alias (omega is this); one notification; errors name frame, dt and omega', () => {
    const q = new Quat(0.1, 0.2, 0.3, 1);
    const want = hamilton(
      axisAngleQuat(unit([0.1, 0.2, 0.3]), Math.hypot(0.1, 0.2, 0.3) * 2),
      unit([0.1, 0.2, 0.3, 1]),
    );
    expect(rotDist(q.integrate(q, 2), want)).toBeLessThan(1e-15);
    expect(notifications(new Quat(), (p) => p.integrate([1, 0, 0], 0.1, 'body'))).toHaveLength(1);
    expect(() => new Quat().integrate([1, 0, 0], 1, 'local')).toThrow(/Quat\.integrate: frame is 'local'/);
    expect(() => new Quat().integrate([1, 0, 0], Infinity)).toThrow(/Quat\.integrate: dt is Infinity/);
    expect(() => new Quat().integrate([1, NaN, 0], 1)).toThrow(/Quat\.integrate: omega\[1\] is NaN/);
  });
});

describe('Quat.lookRotation (docs/rotations.md#look-rotation)', () => {
  it('+z along forward, +y the part of up perpendicular to it (Gram-Schmidt)', () => {
    property(
      fc.property(vecArb(), vecArb(), (f, up) => {
        const z = unit(f);
        const upPerp = up.map((c, i) => c - dot3(up, z) * z[i]);
        fc.pre(Math.hypot(...upPerp) > 1e-3 * Math.hypot(...up));
        const q = new Quat().lookRotation(f, up);
        expect(dist3(rotate(q, [0, 0, 1]), z)).toBeLessThan(1e-12);
        expect(dist3(rotate(q, [0, 1, 0]), unit(upPerp))).toBeLessThan(1e-12);
        expect(dist3(rotate(q, [1, 0, 0]), cross3(unit(upPerp), z))).toBeLessThan(1e-12);
      }),
      RUNS,
    );
    // default up = +y: looking along +x turns +z to +x about +y
    expect(new Quat().lookRotation([2, 0, 0])).toEqualRotation(axisAngleQuat([0, 1, 0], Math.PI / 2), 1e-15);
  });

  it('up parallel to forward: the shortest arc from +z, finite', () => {
    for (const f of [
      [0, 1, 0],
      [0, -3, 0],
      [0, 0, -1],
      [0, 0, 1],
      [1, 2, 3],
    ]) {
      const q = new Quat().lookRotation(
        f,
        f.map((c) => c * -2),
      );
      expect([...q]).toEqual([...new Quat().fromUnitVectors([0, 0, 1], f)]);
      expect(dist3(rotate(q, [0, 0, 1]), unit(f))).toBeLessThan(1e-15);
    }
    expect(new Quat().lookRotation([0, 1, 0])).toEqualRotation(axisAngleQuat([-1, 0, 0], Math.PI / 2), 1e-15);
  });

  it('alias (forward is this); one notification; errors', () => {
    const q = new Quat(1, 1, 0, 7);
    expect(rotDist(q.lookRotation(q, [0, 0, 1]), new Quat().lookRotation([1, 1, 0], [0, 0, 1]))).toBe(0);
    expect(notifications(new Quat(), (p) => p.lookRotation([1, 0, 0]))).toHaveLength(1);
    expect(notifications(new Quat(), (p) => p.lookRotation([0, 1, 0]))).toHaveLength(1);
    expect(() => new Quat().lookRotation([0, 0, 0])).toThrow(/Quat\.lookRotation: forward is \(0, 0, 0\)/);
    expect(() => new Quat().lookRotation([0, 0, 1], [NaN, 1, 0])).toThrow(
      /Quat\.lookRotation: up\[0\] is NaN/,
    );
  });
});

describe('no NaN from finite input (fuzz, extremes included)', () => {
  it('rotateTowards by 0 towards a rotation a subnormal away stays put (was NaN: cos Ω/sin Ω overflowed)', () => {
    // found by the fuzz below (seed 1788311917): q and p differ by 5e-324 in y
    const q = new Quat(0, 0, -0.5590204376664931, 0.829153876111764);
    const p = [0, -5e-324, -0.5590204376664931, 0.829153876111764];
    expect([...q.clone().rotateTowards(p, 0)]).toEqual([...q]);
    expect(rotDist(q.clone().rotateTowards(p, 1e-320), q)).toBeLessThan(1e-15);
  });
  const finiteQuat = (q) => q.every(Number.isFinite);
  it('every method, any finite doubles', () => {
    property(
      fc.property(
        fc.tuple(anyFinite(), anyFinite(), anyFinite()),
        fc.tuple(anyFinite(), anyFinite(), anyFinite()),
        fc.double({ min: -1e300, max: 1e300, noNaN: true }),
        (a, b, t) => {
          const nonZero = (v) => v.some((c) => c !== 0);
          if (nonZero(a) && nonZero(b)) {
            expect(finiteQuat(new Quat().fromUnitVectors(a, b))).toBe(true);
            expect(finiteQuat(new Quat().lookRotation(a, b))).toBe(true);
          }
          expect(finiteQuat(new Quat().fromRotationVector(a))).toBe(true);
          const q = new Quat(a[0], a[1], a[2], b[0]);
          if (nonZero([...q])) {
            expect(q.toRotationVector([0, 0, 0]).every(Number.isFinite)).toBe(true);
            expect(finiteQuat(q.clone().pow(t))).toBe(true);
          }
          const u = new Quat().fromRotationVector(b);
          const v = new Quat().fromRotationVector(a);
          expect(Number.isFinite(u.angleTo(v))).toBe(true);
          expect(finiteQuat(u.clone().rotateTowards(v, Math.abs(t)))).toBe(true);
          if (Number.isFinite(a[0] * t) && Number.isFinite(a[1] * t) && Number.isFinite(a[2] * t)) {
            expect(finiteQuat(u.clone().integrate(a, t))).toBe(true);
          }
        },
      ),
      { numRuns: 3000 },
    );
  });
});
