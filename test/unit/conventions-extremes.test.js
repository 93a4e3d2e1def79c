// Euler conventions, Euler, Quat.fromEuler/rotateX/Y/Z, slerp with angles to 1e6 rad and beyond.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat3 } from 'gl-matrix';
import { ELEMENTARY, columnMajor, mul, quatMatrix } from '../oracles.js';
import {
  Mat3,
  Mat4,
  Quat,
  Euler,
  quatFromEuler,
  eulerFromQuat,
  mat4FromEuler,
  eulerFromMat4,
  isGimbalLocked,
  parseSequence,
} from '../../src/math/index.js';
import {
  MIN,
  RUNS,
  QUICK,
  pow2,
  signedPow2,
  dir,
  subnormalInts,
  anyFinite,
  angle,
  hugeAngle,
  unitQuat,
  seq,
  order,
  hyp,
  unit,
  allFinite,
  maxAbsDiff,
  rotOfQuat,
  rotScale,
  eulerMatrix,
  upper,
  orthoError,
  det3,
  inCanonicalRange,
} from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

describe('Euler conventions with angles to 1e6 rad and beyond', () => {
  it('quatFromEuler and mat4FromEuler equal the product of elementary rotations (24 sequences)', () => {
    property(
      fc.property(fc.array(angle, { minLength: 3, maxLength: 3 }), seq, (a, s) => {
        const want = eulerMatrix(a, s);
        const m = mat4FromEuler(new Array(16), a, s);
        expect(maxAbsDiff(upper(m), want)).toBeLessThanOrEqual(1e-13);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
        const q = quatFromEuler([0, 0, 0, 0], a, s);
        expect(Math.abs(hyp(q) - 1)).toBeLessThanOrEqual(1e-14);
        // quatFromEuler halves the angles; at 1e6 rad, a/2 and a differ by a few ulp of 1e6.
        expect(maxAbsDiff(rotOfQuat(q), want)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('angles up to 1e300 rad still give a rotation', () => {
    property(
      fc.property(fc.array(hugeAngle, { minLength: 3, maxLength: 3 }), seq, (a, s) => {
        const m = mat4FromEuler(new Array(16), a, s);
        expect(allFinite(m)).toBe(true);
        expect(orthoError(upper(m))).toBeLessThanOrEqual(1e-14);
        expect(det3(upper(m))).toBeCloseTo(1, 13);
        const q = quatFromEuler([0, 0, 0, 0], a, s);
        expect(Math.abs(hyp(q) - 1)).toBeLessThanOrEqual(1e-14);
        expect(typeof isGimbalLocked(a, s)).toBe('boolean');
      }),
      RUNS,
    );
  });

  it('eulerFromQuat of 2^e·q and of subnormal quaternions: canonical angles of the same rotation', () => {
    property(
      fc.property(
        fc.oneof(
          unitQuat.chain((q) => pow2.map((s) => [q, q.map((c) => c * s)])),
          subnormalInts(4).map((k) => [unit(k), k.map((c) => c * MIN)]),
        ),
        seq,
        ([q, scaled], s) => {
          const a = eulerFromQuat([0, 0, 0], scaled, s);
          expect(allFinite(a)).toBe(true);
          expect(inCanonicalRange(a, s)).toBe(true);
          expect(maxAbsDiff(eulerMatrix(a, s), rotOfQuat(q))).toBeLessThanOrEqual(1e-9);
        },
      ),
      RUNS,
    );
  });

  it('eulerFromMat4 of R·S with scales ±2^-1000 … 2^1000 (positive determinant): the angles of R', () => {
    property(
      fc.property(unitQuat, fc.array(pow2, { minLength: 3, maxLength: 3 }), seq, (q, s, sq) => {
        const R = rotOfQuat(q);
        const M = rotScale(q, s, [7, 8, 9]);
        const a = eulerFromMat4([0, 0, 0], M, sq);
        expect(inCanonicalRange(a, sq)).toBe(true);
        expect(maxAbsDiff(eulerMatrix(a, sq), R)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('eulerFromMat4 of a rotation with subnormal columns (k·MIN)', () => {
    // k·MIN·Rz(45°) with the 45° entries written as k·MIN each: the columns (k, k, 0)·MIN have
    // an exact direction, but their length k·√2·MIN is not on the subnormal grid.
    property(
      fc.property(fc.integer({ min: 1, max: 2 ** 20 }), seq, (k, sq) => {
        const c = k * MIN;
        const M = [c, c, 0, 0, -c, c, 0, 0, 0, 0, c, 0, 0, 0, 0, 1];
        const a = eulerFromMat4([0, 0, 0], M, sq);
        const h = Math.SQRT1_2;
        expect(maxAbsDiff(eulerMatrix(a, sq), [h, h, 0, -h, h, 0, 0, 0, 1])).toBeLessThanOrEqual(1e-12);
      }),
      QUICK,
    );
  });

  it('eulerFromMat4 of arbitrary finite matrices (shear, mirror, extremes): finite canonical angles', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), seq, (m, sq) => {
        const cols = [0, 4, 8].map((c) => [m[c], m[c + 1], m[c + 2]]);
        if (cols.some((col) => col.every((x) => x === 0))) {
          expect(() => eulerFromMat4([0, 0, 0], m, sq)).toThrow(RangeError);
          return;
        }
        const a = eulerFromMat4([0, 0, 0], m, sq);
        expect(allFinite(a)).toBe(true);
        expect(inCanonicalRange(a, sq)).toBe(true);
      }),
      RUNS,
    );
  });

  it('eulerFromMat4 of a sheared rotation: finite, canonical, and exact for zero shear', () => {
    property(
      fc.property(unitQuat, fc.double({ min: -1e6, max: 1e6, noNaN: true }), seq, (q, k, sq) => {
        const R = rotOfQuat(q);
        // R·H with H the shear x += k·y: column 1 becomes R·(k, 1, 0).
        const c1 = [R[3] + k * R[0], R[4] + k * R[1], R[5] + k * R[2]];
        const M = [R[0], R[1], R[2], 0, ...c1, 0, R[6], R[7], R[8], 0, 0, 0, 0, 1];
        const a = eulerFromMat4([0, 0, 0], M, sq);
        expect(allFinite(a)).toBe(true);
        expect(inCanonicalRange(a, sq)).toBe(true);
        if (k === 0) expect(maxAbsDiff(eulerMatrix(a, sq), R)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('isGimbalLocked at the singular value plus 2πk for angles near 1e6 rad', () => {
    property(
      fc.property(
        seq,
        fc.integer({ min: -159000, max: 159000 }),
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        (s, k, other) => {
          const proper = parseSequence(s).proper;
          const singular = (proper ? 0 : Math.PI / 2) + 2 * Math.PI * k;
          expect(isGimbalLocked([other, singular, -other], s, 1e-6)).toBe(true);
          expect(isGimbalLocked([other, singular + 1e-3, other], s, 1e-6)).toBe(false);
        },
      ),
      RUNS,
    );
  });

  it('Euler: reorder, fromQuaternion, fromRotationMatrix keep the rotation for any finite input', () => {
    property(
      fc.property(
        fc.array(angle, { minLength: 3, maxLength: 3 }),
        order,
        order,
        unitQuat,
        pow2,
        (a, o1, o2, q, s) => {
          const e = new Euler(a[0], a[1], a[2], o1);
          const before = eulerMatrix(
            [...o1].map((ch) => a[ch.charCodeAt(0) - 88]),
            o1,
          );
          e.reorder(o2);
          expect(e.order).toBe(o2);
          const after = eulerMatrix(
            [...o2].map((ch) => e[ch.charCodeAt(0) - 88]),
            o2,
          );
          expect(maxAbsDiff(after, before)).toBeLessThanOrEqual(1e-9);
          const f = new Euler().fromQuaternion(
            q.map((c) => c * s),
            o1,
          );
          expect(
            maxAbsDiff(
              eulerMatrix(
                [...o1].map((ch) => f[ch.charCodeAt(0) - 88]),
                o1,
              ),
              rotOfQuat(q),
            ),
          ).toBeLessThanOrEqual(1e-9);
          const R = rotOfQuat(q);
          const M = [
            R[0] * s,
            R[1] * s,
            R[2] * s,
            0,
            R[3],
            R[4],
            R[5],
            0,
            R[6] / s,
            R[7] / s,
            R[8] / s,
            0,
            0,
            0,
            0,
            1,
          ];
          const g = new Euler().fromRotationMatrix(M, o2);
          expect(
            maxAbsDiff(
              eulerMatrix(
                [...o2].map((ch) => g[ch.charCodeAt(0) - 88]),
                o2,
              ),
              R,
            ),
          ).toBeLessThanOrEqual(1e-9);
        },
      ),
      RUNS,
    );
  });

  it('Quat.fromEuler, rotateX/Y/Z and Mat3.rotate with angles to 1e6 rad (and 1e300) stay rotations', () => {
    property(
      fc.property(
        fc.array(angle, { minLength: 3, maxLength: 3 }),
        order,
        unitQuat,
        hugeAngle,
        (a, o, q, big) => {
          const e = new Euler(a[0], a[1], a[2], o);
          const fromE = new Quat().fromEuler(e);
          expect(
            maxAbsDiff(
              rotOfQuat(fromE),
              eulerMatrix(
                [...o].map((ch) => a[ch.charCodeAt(0) - 88]),
                o,
              ),
            ),
          ).toBeLessThanOrEqual(1e-9);
          for (const [k, name] of [
            [0, 'rotateX'],
            [1, 'rotateY'],
            [2, 'rotateZ'],
          ]) {
            const r = new Quat(...q)[name](a[k]);
            expect(
              maxAbsDiff(rotOfQuat(r), columnMajor(mul(quatMatrix(q), ELEMENTARY['xyz'[k]](a[k])))),
            ).toBeLessThanOrEqual(1e-9);
            const rb = new Quat(...q)[name](big);
            expect(Math.abs(rb.len() - 1)).toBeLessThanOrEqual(1e-14);
          }
          const m = new Mat3().rotate(big);
          expect(allFinite(m)).toBe(true);
          expect(Math.abs(m[0] * m[4] - m[1] * m[3] - 1)).toBeLessThanOrEqual(1e-15);
          const m2 = new Mat3().rotate(a[0]);
          expect(maxAbsDiff(m2, mat3.fromRotation(mat3.create(), a[0]))).toBeLessThanOrEqual(1e-15);
        },
      ),
      RUNS,
    );
  });

  it('Quat.slerp and nlerp of unit quaternions: unit, finite, endpoints right (equal and opposite inputs too)', () => {
    const pair = fc.oneof(
      fc.tuple(unitQuat, unitQuat),
      unitQuat.map((q) => [q, q]),
      unitQuat.map((q) => [q, q.map((x) => -x)]),
      unitQuat.map((q) => [q, unit(q.map((x, i) => x + (i === 0 ? 1e-9 : 0)))]),
    );
    property(
      fc.property(pair, fc.double({ min: 0, max: 1, noNaN: true }), fc.boolean(), ([a, b], t, shortest) => {
        const s = new Quat(...a).slerp(b, t, shortest);
        const n = new Quat(...a).nlerp(b, t, shortest);
        for (const r of [s, n]) {
          expect(allFinite(r)).toBe(true);
          expect(Math.abs(r.len() - 1)).toBeLessThanOrEqual(1e-14);
        }
        const s0 = new Quat(...a).slerp(b, 0, shortest);
        expect(maxAbsDiff(rotOfQuat(s0), rotOfQuat(a))).toBeLessThanOrEqual(1e-12);
        // (Nearly opposite inputs without `shortest` are the KNOWN slerp case, tested below.)
        const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        if (shortest || dot > -1 + 1e-6 || dot === -1) {
          const s1 = new Quat(...a).slerp(b, 1, shortest);
          expect(maxAbsDiff(rotOfQuat(s1), rotOfQuat(b))).toBeLessThanOrEqual(1e-9);
        }
      }),
      RUNS,
    );
  });

  it('Quat.slerp(a, b, 1, false) is b for nearly opposite a and b', () => {
    property(
      fc.property(unitQuat, dir(4), fc.double({ min: 1e-7, max: 1e-3, noNaN: true }), (a, d, eps) => {
        const b = unit(a.map((x, i) => -x + eps * d[i]));
        const s1 = new Quat(...a).slerp(b, 1, false);
        expect(maxAbsDiff(s1, b)).toBeLessThanOrEqual(1e-9);
      }),
      { ...QUICK, examples: [[[0, 0, 0, 1], [1, 0, 0, 0], 1e-7]] },
    );
  });

  it('Quat.fromMatrix3, Mat4.fromQuaternion, compose, Mat3.fromQuaternion of rotations', () => {
    property(
      fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
        const R = rotOfQuat(q);
        const back = new Quat().fromMatrix3(R);
        expect(maxAbsDiff(rotOfQuat(back), R)).toBeLessThanOrEqual(1e-14);
        expect(maxAbsDiff(upper(new Mat4().fromQuaternion(q)), R)).toBeLessThanOrEqual(1e-15);
        expect(maxAbsDiff(new Mat3().fromQuaternion(q), R)).toBeLessThanOrEqual(1e-15);
        const C = new Mat4().compose(q, [1e300, -1e300, MIN], s);
        expect(allFinite(C)).toBe(true);
        for (let c = 0; c < 3; c++) {
          for (let r = 0; r < 3; r++)
            expect(Math.abs(C[4 * c + r] / s[c] - R[3 * c + r])).toBeLessThanOrEqual(1e-15);
        }
      }),
      RUNS,
    );
  });
});
