// The fast paths added for speed (bench/RESULTS.md) and their boundaries: Mat4 multiply and inverse
// of affine matrices, the one-function Mat4.decompose (fast range of column lengths, slow
// branch beyond it), Euler.fromRotationMatrix without the finite pre-test and with atan in
// place of atan2. Oracles: gl-matrix (float64), three.js, products written in the test.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import * as THREE from 'three';
import { Mat4 } from '../../src/math/Mat4.js';
import { Quat } from '../../src/math/Quat.js';
import { Euler } from '../../src/math/Euler.js';
import { closeTo, quatEqual, num, vec3, unitQuat, posScale, lessonQuatMatrix } from './helpers/matchers.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

/** An affine TRS matrix (last row 0 0 0 1) built by gl-matrix, scales of either sign. */
const affine = fc
  .tuple(unitQuat(), vec3(), fc.tuple(posScale(), posScale(), posScale()), fc.boolean())
  .map(([q, p, s, mirror]) => glm.fromRotationTranslationScale([], q, p, mirror ? [-s[0], s[1], s[2]] : s));

/** The same matrix with its last row moved off 0 0 0 1 by one entry. */
const nearAffine = fc
  .tuple(affine, fc.integer({ min: 0, max: 3 }), fc.constantFrom(2 ** -52, -(2 ** -40), 1e-3))
  .map(([m, r, d]) => {
    const n = m.slice();
    n[4 * r + 3] += d;
    return n;
  });

describe('Mat4.multiply of affine matrices', () => {
  it('equals the general product (gl-matrix), for every aliasing; last row exactly 0 0 0 1', () => {
    property(
      fc.property(affine, affine, (a, b) => {
        const want = glm.multiply([], a, b);
        const out = new Mat4();
        expect(out.multiply(new Mat4(...a), new Mat4(...b))).toBe(out);
        expect(closeTo(out, want, 1e-14)).toBe(true);
        expect([out[3], out[7], out[11], out[15]]).toEqual([0, 0, 0, 1]);
        const A = new Mat4(...a);
        expect(closeTo(A.multiply(A, new Mat4(...b)), want, 1e-14)).toBe(true);
        const B = new Mat4(...b);
        expect(closeTo(B.multiply(new Mat4(...a), B), want, 1e-14)).toBe(true);
        const S = new Mat4(...a);
        expect(closeTo(S.multiply(S, S), glm.multiply([], a, a), 1e-14)).toBe(true);
        expect(closeTo(new Mat4(...b).premultiply(new Mat4(...a)), want, 1e-14)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('a last row off 0 0 0 1 (by as little as 2^-52) takes the general product', () => {
    property(
      fc.property(affine, nearAffine, (a, n) => {
        expect(
          closeTo(new Mat4().multiply(new Mat4(...a), new Mat4(...n)), glm.multiply([], a, n), 1e-14),
        ).toBe(true);
        expect(
          closeTo(new Mat4().multiply(new Mat4(...n), new Mat4(...a)), glm.multiply([], n, a), 1e-14),
        ).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('the translation column is the same as T(a)·b written out', () => {
    const a = new Mat4().translate([1, 2, 3]);
    const b = new Mat4().compose([0, 0, Math.SQRT1_2, Math.SQRT1_2], [4, 5, 6], [2, 2, 2]);
    const m = new Mat4().multiply(a, b);
    expect([m[12], m[13], m[14], m[15]]).toEqual([5, 7, 9, 1]);
  });
});

describe('Mat4.inverse of affine matrices', () => {
  it('matches gl-matrix invert and gives m·m⁻¹ = I, aliased and not', () => {
    property(
      fc.property(affine, (a) => {
        const want = glm.invert([], a);
        const out = new Mat4().fill(7);
        expect(out.inverse(new Mat4(...a))).toBe(out);
        expect(closeTo(out, want, 1e-12)).toBe(true);
        expect([out[3], out[7], out[11], out[15]]).toEqual([0, 0, 0, 1]);
        const A = new Mat4(...a);
        expect(closeTo(A.inverse(), want, 1e-12)).toBe(true);
        expect(closeTo(glm.multiply([], a, out), glm.identity([]), 1e-12)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('near-affine matrices take the general path and still match gl-matrix', () => {
    property(
      fc.property(nearAffine, (n) => {
        const want = glm.invert([], n);
        expect(closeTo(new Mat4().inverse(n), want, 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  it('a non-finite translation or a singular / subnormal-determinant upper 3x3 still follows the general rules', () => {
    for (const t of [NaN, Infinity, -Infinity]) {
      const m = new Mat4().translate([1, t, 2]);
      expect([...new Mat4().fill(3).inverse(m)]).toEqual(new Array(16).fill(0));
    }
    expect([...new Mat4().fill(3).inverse(new Mat4().scale([1, 0, 1]))]).toEqual(new Array(16).fill(0));
    // det = 2^-1050 (subnormal): the general path divides the cofactors by it.
    const tiny = new Mat4().scale([2 ** -350, 2 ** -350, 2 ** -350]).setPosition([2 ** -350, 0, 0]);
    const inv = new Mat4().inverse(tiny);
    expect(closeTo(inv, [2 ** 350, 0, 0, 0, 0, 2 ** 350, 0, 0, 0, 0, 2 ** 350, 0, -1, 0, 0, 1], 1e-15)).toBe(
      true,
    );
  });
});

describe('Mat4.decompose fast path and its boundary', () => {
  /** R(q)·diag(s) with translation p, as a column-major 4x4, written out from docs/lesson.md#quaternion-matrix. */
  const rotScale = (q, s, p) => {
    const R = lessonQuatMatrix(q);
    const m = new Array(16).fill(0);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[4 * c + r] = R[r][c] * s[c];
    m[12] = p[0];
    m[13] = p[1];
    m[14] = p[2];
    m[15] = 1;
    return m;
  };
  // Squared lengths just inside and just outside [2^-300, 2^300], and ordinary ones.
  const scales = fc.constantFrom(
    2 ** 150,
    2 ** 149.9,
    2 ** 150.1,
    2 ** -150,
    2 ** -149.9,
    2 ** -150.1,
    1,
    0.3,
    7,
  );

  it('recovers q, p and s on both sides of the fast range (three.js decompose agrees)', () => {
    property(
      fc.property(unitQuat(), fc.tuple(scales, scales, scales), fc.boolean(), vec3(), (q, s, mirror, p) => {
        const ss = [mirror ? -s[0] : s[0], s[1], s[2]];
        const m = new Mat4(...rotScale(q, ss, p));
        const dq = new Quat();
        const dp = [0, 0, 0];
        const ds = [0, 0, 0];
        expect(m.decompose(dq, dp, ds)).toBe(m);
        expect(dp).toEqual(p);
        expect(Math.abs(dq.len() - 1)).toBeLessThanOrEqual(1e-15);
        for (let i = 0; i < 3; i++)
          expect(Math.abs(ds[i] - ss[i]) / Math.abs(ss[i])).toBeLessThanOrEqual(1e-14);
        // A mirror in x: R(q)·diag(-1, 1, 1) is what decompose returns as rotation · scale.
        if (!mirror) expect(quatEqual(dq, q, 1e-13)).toBe(true);
        else {
          const t = new THREE.Matrix4().fromArray(m);
          const tq = new THREE.Quaternion();
          t.decompose(new THREE.Vector3(), tq, new THREE.Vector3());
          expect(quatEqual(dq, [tq.x, tq.y, tq.z, tq.w], 1e-12)).toBe(true);
        }
      }),
      { numRuns: 1000 },
    );
  });

  it('all four Shepperd branches (largest of w, x, y, z) give the rotation back', () => {
    for (const q of [
      [0.1, 0.2, 0.3, 0.927],
      [0.927, 0.1, -0.3, 0.2],
      [0.2, -0.927, 0.1, 0.3],
      [-0.3, 0.1, 0.927, 0.2],
    ]) {
      const l = Math.hypot(...q);
      const u = q.map((v) => v / l);
      const dq = new Quat();
      new Mat4(...rotScale(u, [2, 3, 0.5], [0, 0, 0])).decompose(dq, [0, 0, 0], [0, 0, 0]);
      expect(quatEqual(dq, u, 1e-15)).toBe(true);
    }
  });

  it('notifies anything with an onChange once (not only a gyrogl Quat); plain arrays need none', () => {
    const m = new Mat4().compose([0, 0, Math.SQRT1_2, Math.SQRT1_2], [1, 2, 3], [2, 3, 4]);
    let n = 0;
    const o = Object.assign([0, 0, 0, 1], { onChange: () => n++ });
    m.getRotation(o);
    expect(n).toBe(1);
    expect(quatEqual(o, [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-15)).toBe(true);
    m.decompose(o, [0, 0, 0], [0, 0, 0]);
    expect(n).toBe(2);
  });

  it('a non-finite entry of the upper 3x3 throws a RangeError naming its index; translation does not matter', () => {
    for (const i of [0, 1, 2, 4, 5, 6, 8, 9, 10]) {
      for (const v of [NaN, Infinity, -Infinity]) {
        const m = new Mat4();
        m[i] = v;
        const q = new Quat(1, 2, 3, 4);
        expect(() => m.decompose(q, [0, 0, 0], [0, 0, 0])).toThrow(
          new RegExp(`^Mat4\\.decompose: m\\[${i}\\] is`),
        );
        expect(() => m.getRotation(q)).toThrow(RangeError);
        expect([...q]).toEqual([1, 2, 3, 4]);
      }
    }
    const q = new Quat();
    new Mat4().setPosition([NaN, Infinity, 0]).getRotation(q);
    expect([...q]).toEqual([0, 0, 0, 1]);
  });
});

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
