// Mat3/Mat4 inverse and getNormalMatrix: finite always, right when the determinant is representable.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { Mat3, Mat4 } from '../../src/math/index.js';
import {
  RUNS,
  QUICK,
  moderate,
  unitQuat,
  hyp,
  allFinite,
  maxAbsDiff,
  rotOfQuat,
} from './helpers/extremes.js';

describe('inverses are finite, and right when the determinant is representable', () => {
  /** T·R·S with scales 2^e (e in [lo, hi]); its inverse S⁻¹·Rᵀ·T⁻¹ in closed form. */
  const affine = (lo, hi) =>
    fc.tuple(
      unitQuat,
      fc.array(fc.integer({ min: lo, max: hi }), { minLength: 3, maxLength: 3 }),
      fc.array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { minLength: 3, maxLength: 3 }),
    );
  /** `tol`: relative accuracy expected (a subnormal determinant carries fewer bits). */
  const check4 =
    (tol) =>
    ([q, e, t]) => {
      const s = e.map((k) => 2 ** k);
      const R = rotOfQuat(q);
      const M = [
        R[0] * s[0],
        R[1] * s[0],
        R[2] * s[0],
        0,
        R[3] * s[1],
        R[4] * s[1],
        R[5] * s[1],
        0,
        R[6] * s[2],
        R[7] * s[2],
        R[8] * s[2],
        0,
        ...t,
        1,
      ];
      const inv = new Mat4().inverse(M);
      expect(allFinite(inv)).toBe(true);
      // Row i of S⁻¹Rᵀ is column i of R divided by s_i; compare row by row, relative to 1/s_i.
      for (let i = 0; i < 3; i++) {
        const wantRow = [R[3 * i], R[3 * i + 1], R[3 * i + 2]].map((x) => x / s[i]);
        const gotRow = [inv[i], inv[4 + i], inv[8 + i]];
        expect(maxAbsDiff(gotRow, wantRow) * s[i]).toBeLessThanOrEqual(tol);
        const tw = -(wantRow[0] * t[0] + wantRow[1] * t[1] + wantRow[2] * t[2]);
        expect(Math.abs(inv[12 + i] - tw) * s[i]).toBeLessThanOrEqual(tol * (1 + hyp(t)));
      }
      const M3 = [
        R[0] * s[0],
        R[1] * s[0],
        R[2] * s[0],
        R[3] * s[1],
        R[4] * s[1],
        R[5] * s[1],
        R[6] * s[2],
        R[7] * s[2],
        R[8] * s[2],
      ];
      const inv3 = new Mat3().inverse(M3);
      const nm = new Mat3().getNormalMatrix(M);
      expect(allFinite(inv3)).toBe(true);
      expect(allFinite(nm)).toBe(true);
      for (let i = 0; i < 3; i++) {
        const wantRow = [R[3 * i], R[3 * i + 1], R[3 * i + 2]].map((x) => x / s[i]);
        expect(maxAbsDiff([inv3[i], inv3[3 + i], inv3[6 + i]], wantRow) * s[i]).toBeLessThanOrEqual(tol);
        // The normal matrix is (M⁻¹)ᵀ: its column i is row i of M⁻¹.
        expect(maxAbsDiff([nm[3 * i], nm[3 * i + 1], nm[3 * i + 2]], wantRow) * s[i]).toBeLessThanOrEqual(
          tol,
        );
      }
    };

  it('scales 2^-330 … 2^330 (normal determinant): the closed-form inverse', () => {
    property(fc.property(affine(-330, 330), check4(1e-9)), RUNS);
  });

  it('scales near 2^-345 (subnormal determinant): still the inverse', () => {
    // det = 2^-1026 … 2^-1056 keeps 18 to 48 bits: relative accuracy 1e-5 at worst.
    property(fc.property(affine(-352, -342), check4(1e-5)), QUICK);
  });

  it('a determinant that under- or overflows gives the documented zero matrix, never NaN', () => {
    for (const s of [1e-300, 1e-120, 1e120, 1e300]) {
      const M = new Mat4().scale([s, s, s]);
      const inv = new Mat4().inverse(M);
      expect(allFinite(inv), String(s)).toBe(true);
      const M3 = new Mat3().scale([s, s]).multiply(new Mat3(s, 0, 0, 0, 1, 0, 0, 0, s));
      expect(allFinite(new Mat3().inverse(M3)), String(s)).toBe(true);
    }
    expect(Array.from(new Mat4().inverse(new Array(16).fill(0)))).toEqual(new Array(16).fill(0));
  });

  // Entries ≤ 1e75 keep every cofactor finite; the inverse itself may honestly overflow to
  // ±Infinity (a nearly singular matrix), but NaN is never a right answer.
  it('arbitrary 4x4 and 3x3 matrices with entries ≤ 1e75 never invert to NaN', () => {
    property(
      fc.property(fc.array(moderate, { minLength: 16, maxLength: 16 }), (a) => {
        const inv = new Mat4().inverse(a);
        expect(inv.some(Number.isNaN)).toBe(false);
        expect(new Mat3().inverse(a.slice(0, 9)).some(Number.isNaN)).toBe(false);
      }),
      {
        ...QUICK,
        examples: [
          [
            [
              4.7168991209119284e-14, 0, 0, 0, 0, -5.888991277050576e-64, 0, 0, 0, 0, 0, 1e75, 0, 0, 9e-323,
              0,
            ],
          ],
        ],
      },
    );
  });
});
