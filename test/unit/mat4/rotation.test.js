// Mat4 and rotations: fromQuaternion, compose = T·R·S, and the way back (getRotation,
// getScaling, getTranslation, decompose) against the docs/lesson.md#quaternion-matrix closed
// form, three.js and gl-matrix; the fast decompose and its boundary; and getRotation,
// decompose and getScaling over the whole finite range (scales ±2^-1000 … ±2^1000, mirrors).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import * as THREE from 'three';
import * as OGL from 'ogl';
import { Mat4 } from '../../../src/math/Mat4.js';
import { Quat } from '../../../src/math/Quat.js';
import { Vec3 } from '../../../src/math/Vec3.js';
import { closeTo, quatEqual, vec3, unitQuat, posScale } from '../helpers/matchers.js';
import {
  MIN,
  RUNS as EXTREME_RUNS,
  QUICK,
  signedPow2,
  anyFinite,
  unitQuat as extremeUnitQuat,
  unit,
  allFinite,
  maxAbsDiff,
  rotOfQuat,
  rotScale,
} from '../helpers/extremes.js';
import { quatMatrix, rowsOf } from '../../oracles.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

const RUNS = { numRuns: 2000 };

describe('Mat4 ↔ quaternion, compose / decompose', () => {
  it('fromQuaternion is docs/lesson.md#quaternion-matrix R(q) and matches gl-matrix fromQuat', () => {
    property(
      fc.property(unitQuat(), (q) => {
        const m = new Mat4().fill(5).fromQuaternion(q);
        expect(closeTo(rowsOf(m).flat(), quatMatrix(q).flat())).toBe(true);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
        expect(closeTo(m, glm.fromQuat([], q))).toBe(true);
      }),
      RUNS,
    );
  });

  it('compose = T·R·S (three.js compose, gl-matrix fromRotationTranslationScale)', () => {
    property(
      fc.property(unitQuat(), vec3(), vec3(5), (q, p, s) => {
        const m = new Mat4().compose(q, p, s);
        const three = new THREE.Matrix4().compose(
          new THREE.Vector3(...p),
          new THREE.Quaternion(...q),
          new THREE.Vector3(...s),
        );
        expect(closeTo(m, three.elements)).toBe(true);
        expect(closeTo(m, glm.fromRotationTranslationScale([], q, p, s))).toBe(true);
      }),
      RUNS,
    );
  });

  it('getRotation is correct under non-uniform scale (2, 3, 4): reference built in the test', () => {
    // Reference: rotation R(q) from docs/lesson.md#quaternion-matrix, columns scaled by 2, 3, 4, translation.
    const q = [0.1, -0.5, 0.7, 0.3];
    const l = Math.hypot(...q);
    const u = q.map((v) => v / l);
    const R = quatMatrix(u);
    const s = [2, 3, 4];
    const m = new Mat4();
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = R[r][c] * s[c];
    m.setPosition([5, -6, 7]);
    const got = new Quat();
    expect(m.getRotation(got)).toBe(m);
    expect(quatEqual(got, u, 1e-14)).toBe(true);
    expect(Math.abs(got.len() - 1)).toBeLessThan(1e-15);
    // OGL's (and gl-matrix's) version mixes rows and columns: not a unit quaternion here.
    const ogl = new OGL.Quat();
    new OGL.Mat4().copy(m).getRotation(ogl);
    expect(Math.abs(Math.hypot(...ogl.slice(0, 4)) - 1)).toBeGreaterThan(0.01);
  });

  it('getRotation / getScaling / getTranslation / decompose recover compose inputs (three.js decompose oracle)', () => {
    property(
      fc.property(
        unitQuat(),
        vec3(),
        posScale(),
        posScale(),
        posScale(),
        fc.boolean(),
        (q, p, sx, sy, sz, mirror) => {
          const s = [mirror ? -sx : sx, sy, sz];
          const m = new Mat4().compose(q, p, s);
          const three = new THREE.Matrix4().fromArray(m);
          const tp = new THREE.Vector3();
          const tq = new THREE.Quaternion();
          const ts = new THREE.Vector3();
          three.decompose(tp, tq, ts);
          const dq = new Quat();
          const dp = new Vec3();
          const ds = new Vec3();
          expect(m.decompose(dq, dp, ds)).toBe(m);
          expect(closeTo(dp, p)).toBe(true);
          expect(closeTo(ds, [ts.x, ts.y, ts.z], 1e-10)).toBe(true);
          expect(quatEqual(dq, [tq.x, tq.y, tq.z, tq.w], 1e-9)).toBe(true);
          if (!mirror) {
            expect(quatEqual(dq, q, 1e-9)).toBe(true);
            expect(closeTo(ds, s, 1e-10)).toBe(true);
          }
          expect(closeTo(new Mat4().compose(dq, dp, ds), m, 1e-9)).toBe(true);
          const gq = new Quat();
          m.getRotation(gq);
          expect(quatEqual(gq, dq, 1e-12)).toBe(true);
          expect(Math.abs(gq.len() - 1)).toBeLessThan(1e-14);
          const gs = new Vec3();
          expect(m.getScaling(gs)).toBe(m);
          expect(closeTo(gs, [sx, sy, sz], 1e-10)).toBe(true);
          const gt = [0, 0, 0];
          m.getTranslation(gt);
          expect(gt).toEqual([m[12], m[13], m[14]]);
          expect(m.getMaxScaleOnAxis()).toBeCloseTo(Math.max(sx, sy, sz), 10);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('getRotation / decompose notify a Quat exactly once, and accept plain arrays', () => {
    const m = new Mat4().compose([0, 0, Math.SQRT1_2, Math.SQRT1_2], [1, 2, 3], [2, 3, 4]);
    const q = new Quat();
    let n = 0;
    q.onChange = () => n++;
    m.getRotation(q);
    expect(n).toBe(1);
    m.decompose(q, [0, 0, 0], [0, 0, 0]);
    expect(n).toBe(2);
    const plain = [0, 0, 0, 0];
    m.getRotation(plain);
    expect(quatEqual(plain, [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-15)).toBe(true);
  });

  it('gl-matrix getRotation agrees with ours when there is no scale', () => {
    property(
      fc.property(unitQuat(), vec3(), (q, p) => {
        const m = new Mat4().compose(q, p, [1, 1, 1]);
        const ours = [0, 0, 0, 0];
        m.getRotation(ours);
        expect(quatEqual(ours, glm.getRotation([], m), 1e-12)).toBe(true);
        expect(quatEqual(ours, q, 1e-12)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});

describe('Mat4.decompose fast path and its boundary', () => {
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

describe('Mat4.getRotation, decompose and getScaling over the whole finite range', () => {
  /** The rotation decompose/getRotation must find for R·diag(s): the x column absorbs a mirror. */
  const expectedRotation = (q, s) => {
    const R = rotOfQuat(q);
    const sign = s.map(Math.sign);
    const mirror = sign[0] * sign[1] * sign[2] < 0;
    const f = [mirror ? -sign[0] : sign[0], sign[1], sign[2]];
    return R.map((x, i) => x * f[Math.floor(i / 3)]);
  };

  it('getRotation and decompose of R·S with scales ±2^-1000 … ±2^1000, mirrors included', () => {
    property(
      fc.property(extremeUnitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
        const M = new Mat4().fromArray(rotScale(q, s, [1e300, -5, MIN]));
        const r = new Quat();
        M.getRotation(r);
        expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
        expect(maxAbsDiff(rotOfQuat(r), expectedRotation(q, s))).toBeLessThanOrEqual(1e-12);
        const r2 = new Quat();
        const pos = [0, 0, 0];
        const scale = [0, 0, 0];
        M.decompose(r2, pos, scale);
        expect(pos).toEqual([1e300, -5, MIN]);
        expect(maxAbsDiff(rotOfQuat(r2), expectedRotation(q, s))).toBeLessThanOrEqual(1e-12);
        const mirror = Math.sign(s[0]) * Math.sign(s[1]) * Math.sign(s[2]) < 0; // the product may underflow
        for (let i = 0; i < 3; i++) {
          const want = Math.abs(s[i]) * (i === 0 && mirror ? -1 : 1);
          expect(Math.abs(scale[i] - want) / Math.abs(want)).toBeLessThanOrEqual(1e-15);
        }
      }),
      { ...EXTREME_RUNS, examples: [[unit([1, 2, 3, 4]), [-(2 ** 600), 2 ** 600, 2 ** 600]]] },
    );
  });

  it('getRotation of a matrix with a subnormal column is a unit quaternion', () => {
    property(
      fc.property(extremeUnitQuat, fc.integer({ min: 1, max: 2 ** 30 }), (q, k) => {
        const r = new Quat();
        new Mat4().fromArray(rotScale(q, [k * MIN, 1, 1])).getRotation(r);
        expect(allFinite(r)).toBe(true);
        expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
      }),
      QUICK,
    );
  });

  it('getRotation of a sheared or arbitrary finite matrix is a finite unit quaternion', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), (a) => {
        // Columns scaled into a moderate range first, so that this property is about shape, not size.
        const m = a.map((x, i) => (i % 4 === 3 || i >= 12 ? x : x / 1e300));
        const r = new Quat();
        try {
          new Mat4().fromArray(m).getRotation(r);
        } catch (err) {
          // Only the subnormal-column case (listed in KNOWN) may throw.
          expect(String(err)).toMatch(/fromMatrix3: m\[\d\] is (Infinity|-Infinity|NaN)/);
          return;
        }
        expect(allFinite(r)).toBe(true);
        if (r.some((x) => x !== 0)) expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
      }),
      EXTREME_RUNS,
    );
  });

  it('getScaling and getMaxScaleOnAxis are the column lengths, for any scale', () => {
    property(
      fc.property(extremeUnitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
        const M = new Mat4().fromArray(rotScale(q, s));
        const sc = [0, 0, 0];
        M.getScaling(sc);
        for (let i = 0; i < 3; i++)
          expect(Math.abs(sc[i] - Math.abs(s[i])) / Math.abs(s[i])).toBeLessThanOrEqual(4e-15);
        const want = Math.max(...s.map(Math.abs));
        expect(Math.abs(M.getMaxScaleOnAxis() - want) / want).toBeLessThanOrEqual(4e-15);
      }),
      {
        ...EXTREME_RUNS,
        examples: [
          [
            [0, 0, 0, 1],
            [2 ** 600, 1, 1],
          ],
        ],
      },
    );
  });
});

describe('Mat4.fromEuler (docs/lesson.md#yxz-matrix)', () => {
  const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
  const angle = fc.double({ min: -7, max: 7, noNaN: true });

  it("'YXZ' is the lesson's written-out R = Ry(α)·Rx(β)·Rz(γ), α = y, β = x, γ = z", () => {
    property(
      fc.property(angle, angle, angle, (x, y, z) => {
        const [c1, s1, c2, s2, c3, s3] = [
          Math.cos(y),
          Math.sin(y),
          Math.cos(x),
          Math.sin(x),
          Math.cos(z),
          Math.sin(z),
        ];
        // rows of the lesson's matrix
        const R = [
          [c1 * c3 + s1 * s2 * s3, s1 * s2 * c3 - c1 * s3, s1 * c2],
          [c2 * s3, c2 * c3, -s2],
          [c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * s2 * c3, c1 * c2],
        ];
        const m = new Mat4().fromEuler(Object.assign([x, y, z], { order: 'YXZ' }));
        for (let r = 0; r < 3; r++)
          for (let c = 0; c < 3; c++) expect(Math.abs(m[4 * c + r] - R[r][c])).toBeLessThan(1e-15);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
        // a plain array is read in order 'YXZ'
        expect(Array.from(new Mat4().fromEuler([x, y, z]))).toEqual(Array.from(m));
      }),
      RUNS,
    );
  });

  it('every order equals three.js makeRotationFromEuler', () => {
    property(
      fc.property(angle, angle, angle, fc.constantFrom(...ORDERS), (x, y, z, order) => {
        const want = new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(x, y, z, order)).elements;
        const m = new Mat4().fromEuler(Object.assign([x, y, z], { order }));
        for (let i = 0; i < 16; i++) expect(Math.abs(m[i] - want[i])).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('an order that is not one of the six is a RangeError naming it; a non-string a TypeError', () => {
    expect(() => new Mat4().fromEuler(Object.assign([0, 0, 0], { order: 'XXY' }))).toThrow(RangeError);
    expect(() => new Mat4().fromEuler(Object.assign([0, 0, 0], { order: 'XXY' }))).toThrow(
      "Mat4.fromEuler: order is 'XXY'; expected one of 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'",
    );
    expect(() => new Mat4().fromEuler(Object.assign([0, 0, 0], { order: 5 }))).toThrow(TypeError);
  });
});
