// The fast paths added for speed and their boundaries: Quat.angleTo's acos branch (against the
// atan2 form), Euler.fromRotationMatrix without the finite pre-test and with atan in place of
// atan2, Quat.fromEuler from quarter-angle tangents.
// Oracles: three.js, products written in the test. Mat4's fast paths (affine multiply and
// inverse, decompose) are tested with the rest of Mat4 in test/unit/mat4/.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import * as THREE from 'three';
import { Mat4 } from '../../src/math/Mat4.js';
import { Quat } from '../../src/math/Quat.js';
import { Euler } from '../../src/math/Euler.js';
import { num } from './helpers/matchers.js';

describe('Euler.fromRotationMatrix fast path', () => {
  const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
  // Quarter and half turns make entries exactly 0 and -0: the quadrant handling of the
  // atan form must agree with Math.atan2 (three.js uses atan2) on them.
  const special = [0, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, Math.PI / 4, 3];

  it('agrees with three.js setFromRotationMatrix on quarter and half turns (±0 entries), every order', () => {
    for (const order of ORDERS) {
      for (const a of special) {
        for (const b of [0, 0.5, -0.5, 1.2]) {
          for (const c of special) {
            const te = new THREE.Euler(a, b, c, order);
            const tm = new THREE.Matrix4().makeRotationFromEuler(te);
            // Exact zeros where cos or sin of a quarter turn is ~6e-17: snap them, keeping the sign.
            const m = tm.elements.map((v) =>
              Math.abs(v) < 1e-15 ? (Object.is(v, -0) || v < 0 ? -0 : 0) : v,
            );
            const got = new Euler(0, 0, 0, order).fromRotationMatrix(m);
            const want = new THREE.Euler().setFromRotationMatrix(new THREE.Matrix4().fromArray(m), order);
            const diff = [got.x - want.x, got.y - want.y, got.z - want.z].map((d) => Math.abs(d));
            // ±π are the same angle; otherwise equal to rounding.
            for (const d of diff) expect(Math.min(d, Math.abs(d - 2 * Math.PI))).toBeLessThanOrEqual(1e-12);
            for (const v of got) expect(Object.is(v, -0)).toBe(false);
          }
        }
      }
    }
  });

  it('scaled columns at the edges of the fast range give the same angles as unit columns', () => {
    property(
      fc.property(
        fc.constantFrom(...ORDERS),
        num(3),
        fc.double({ min: -1.4, max: 1.4, noNaN: true }),
        num(3),
        fc.tuple(
          fc.constantFrom(2 ** 150, 2 ** 150.1, 2 ** -150, 2 ** -150.1, 1, 3),
          fc.constantFrom(2 ** 150, 2 ** -150.1, 1),
          fc.constantFrom(2 ** -150, 2 ** 150.1, 0.25),
        ),
        (order, a, b, c, s) => {
          const unit = new Mat4().fromQuaternion(new Quat().fromEuler(new Euler(a, b, c, order)));
          const scaled = new Mat4().copy(unit).scale(s);
          const e1 = new Euler(0, 0, 0, order).fromRotationMatrix(unit);
          const e2 = new Euler(0, 0, 0, order).fromRotationMatrix(scaled);
          // Equal up to rounding, where ±π count as one angle: an entry that is zero in exact
          // arithmetic is rounding noise of either sign, so π can come out as -π.
          for (let i = 0; i < 3; i++) {
            const d = Math.abs(e2[i] - e1[i]);
            expect(Math.min(d, Math.abs(d - 2 * Math.PI))).toBeLessThanOrEqual(1e-13);
          }
        },
      ),
      { numRuns: 500 },
    );
  });

  it('an entry in the translation or last row that is not finite is ignored', () => {
    const m = new Mat4().rotate(0.7, [1, 2, 3]);
    const want = new Euler().fromRotationMatrix(m);
    for (const i of [3, 7, 11, 12, 13, 14, 15]) {
      const n = new Mat4().copy(m);
      n[i] = NaN;
      expect([...new Euler().fromRotationMatrix(n)]).toEqual([...want]);
    }
  });
});

describe('Quat.fromEuler from quarter-angle tangents', () => {
  /** Hamilton product, [x, y, z, w]. */
  const mul = (a, b) => [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
  /** The elementary quaternion of angle a about axis i, from Math.sin / Math.cos. */
  const elem = (i, a) => {
    const q = [0, 0, 0, Math.cos(a / 2)];
    q[i] = Math.sin(a / 2);
    return q;
  };
  const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
  const anyAngle = fc.oneof(
    num(Math.PI),
    num(50),
    fc.double({ min: -1e300, max: 1e300, noNaN: true }),
    fc.integer({ min: -8, max: 8 }).map((k) => (k * Math.PI) / 2),
    fc.constantFrom(0, -0, 1e-300, -5e-324, Math.PI, -Math.PI, 2 * Math.PI),
  );

  it('equals the product of the three elementary quaternions in the order, to ~1e-15, and is unit', () => {
    property(
      fc.property(fc.constantFrom(...ORDERS), anyAngle, anyAngle, anyAngle, (order, x, y, z) => {
        const angles = [x, y, z];
        const axes = [...order].map((c) => c.charCodeAt(0) - 88);
        const want = mul(
          mul(elem(axes[0], angles[axes[0]]), elem(axes[1], angles[axes[1]])),
          elem(axes[2], angles[axes[2]]),
        );
        const q = new Quat().fromEuler(new Euler(x, y, z, order));
        for (let i = 0; i < 4; i++) expect(Math.abs(q[i] - want[i])).toBeLessThanOrEqual(2e-15);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThanOrEqual(2e-15);
      }),
      { numRuns: 3000 },
    );
  });

  it('gives the identity for zero angles and exact quarter and half turns about one axis', () => {
    const q = new Quat().fromEuler(new Euler(-0, 0, 0, 'XYZ'));
    expect([...q].map(Math.abs)).toEqual([0, 0, 0, 1]);
    const h = new Quat().fromEuler(new Euler(0, Math.PI / 2, 0));
    expect(Math.abs(h[1] - Math.SQRT1_2)).toBeLessThanOrEqual(2 ** -53);
    expect(Math.abs(h[3] - Math.SQRT1_2)).toBeLessThanOrEqual(2 ** -53);
    const p = new Quat().fromEuler(new Euler(0, 0, Math.PI));
    expect(Math.abs(p[2] - 1)).toBeLessThanOrEqual(2 ** -52);
    expect(Math.abs(p[3])).toBeLessThanOrEqual(2e-16);
  });
});

describe('Euler.fromRotationMatrix on matrices that are not rotations', () => {
  it('a zero row i in columns i and j (the γ entries) gives γ = 0, not NaN', () => {
    // 'YXZ': i = y. Column y (m[4..6]) has its y entry m[5] = 0, column x has m[1] = 0.
    const m = new Mat4(1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1);
    const e = new Euler(0, 0, 0, 'YXZ').fromRotationMatrix(m);
    for (const v of e) expect(Number.isFinite(v)).toBe(true);
    expect(e.z).toBe(0);
  });
});

describe('Quat.angleTo: the acos branch beyond 90° (docs/performance.md#angleto)', () => {
  // The textbook form, written here: θ = 2·atan2(|vec r|, |w r|) with r = q⁻¹·p.
  const textbook = (p, q) => {
    const [px, py, pz, pw] = p;
    const [qx, qy, qz, qw] = q;
    const x = qw * px - pw * qx - (qy * pz - qz * py);
    const y = qw * py - pw * qy - (qz * px - qx * pz);
    const z = qw * pz - pw * qz - (qx * py - qy * px);
    const w = qw * pw + qx * px + qy * py + qz * pz;
    return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
  };
  const unitQ = fc
    .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
    .filter((v) => Math.hypot(...v) > 0.1)
    .map((v) => v.map((c) => c / Math.hypot(...v)));

  it('agrees with 2·atan2(|vec r|, |w r|) on both sides of 90°, for q and −q', () => {
    property(
      fc.property(unitQ, unitQ, (p, q) => {
        const want = textbook(p, q);
        const P = new Quat(...p);
        expect(Math.abs(P.angleTo(q) - want)).toBeLessThanOrEqual(1e-14);
        expect(Math.abs(P.angleTo(q.map((c) => -c)) - want)).toBeLessThanOrEqual(1e-14);
      }),
      { numRuns: 3000 },
    );
    // right at the switch: cos(θ/2) = √½, θ = 90°
    const q = new Quat().fromAxisAngle([0, 1, 0], Math.PI / 2);
    expect(Math.abs(new Quat().angleTo(q) - Math.PI / 2)).toBeLessThanOrEqual(1e-15);
  });
});
