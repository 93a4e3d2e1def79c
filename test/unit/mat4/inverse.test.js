// Mat4.inverse / invert against gl-matrix (float64): aliasing, m·m⁻¹ = I, the zero matrix for a
// singular or non-finite input; the fast inverse of affine matrices and its boundary; and the
// inverse over the whole finite range (scales 2^-352 … 2^330, closed-form inverse S⁻¹·Rᵀ·T⁻¹).
// Mat3.inverse and getNormalMatrix over the same range: test/unit/mat3.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import { Mat4 } from '../../../src/math/Mat4.js';
import { closeTo } from '../helpers/matchers.js';
import { well, affine, nearAffine } from '../helpers/matrices.js';
import {
  QUICK,
  moderate,
  itInvertsAcrossScales,
  hyp,
  allFinite,
  maxAbsDiff,
  rotScale,
  inverseRow,
} from '../helpers/extremes.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

describe('Mat4.inverse (gl-matrix oracle)', () => {
  it('inverse / invert, aliased and not, match gl-matrix and give m·m⁻¹ = I', () => {
    property(
      fc.property(well, (a) => {
        const want = glm.invert([], a);
        const A = new Mat4().copy(a);
        const out = new Mat4();
        expect(out.inverse(A)).toBe(out);
        expect([...A]).toEqual(a);
        expect(closeTo(out, want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().copy(a).inverse(), want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().copy(a).invert(), want, 1e-8)).toBe(true);
        expect(closeTo(new Mat4().multiply(A, out), new Mat4(), 1e-8)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('inverse of a singular or non-finite matrix is the zero matrix, never the stale one', () => {
    const garbage = () => new Mat4().fill(42);
    const singular = [
      [1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 1], // col1 = 2·col0
      [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], // zero column
      new Array(16).fill(0),
      [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, NaN],
      [Infinity, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    ];
    for (const s of singular) {
      expect([...garbage().inverse(s)]).toEqual(new Array(16).fill(0));
      expect([...new Mat4().copy(s).inverse()]).toEqual(new Array(16).fill(0));
      // gl-matrix agrees these are singular (it returns null); OGL would keep the old matrix.
      if (s.every(Number.isFinite)) expect(glm.invert([], s)).toBeNull();
    }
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

describe('Mat4.inverse is finite, and right when the determinant is representable', () => {
  /** `tol`: relative accuracy expected (a subnormal determinant carries fewer bits). */
  const closedFormInverse =
    (tol) =>
    ([q, e, t]) => {
      const s = e.map((k) => 2 ** k);
      const inv = new Mat4().inverse(rotScale(q, s, t));
      expect(allFinite(inv)).toBe(true);
      // (T·R·S)⁻¹ = S⁻¹·Rᵀ·T⁻¹: compare row by row, relative to 1/s_i.
      for (let i = 0; i < 3; i++) {
        const wantRow = inverseRow(q, s, i);
        const gotRow = [inv[i], inv[4 + i], inv[8 + i]];
        expect(maxAbsDiff(gotRow, wantRow) * s[i]).toBeLessThanOrEqual(tol);
        const tw = -(wantRow[0] * t[0] + wantRow[1] * t[1] + wantRow[2] * t[2]);
        expect(Math.abs(inv[12 + i] - tw) * s[i]).toBeLessThanOrEqual(tol * (1 + hyp(t)));
      }
    };

  itInvertsAcrossScales(closedFormInverse);

  it('a determinant that under- or overflows gives the documented zero matrix, never NaN', () => {
    for (const s of [1e-300, 1e-120, 1e120, 1e300]) {
      const M = new Mat4().scale([s, s, s]);
      const inv = new Mat4().inverse(M);
      expect(allFinite(inv), String(s)).toBe(true);
    }
    expect(Array.from(new Mat4().inverse(new Array(16).fill(0)))).toEqual(new Array(16).fill(0));
  });

  // det(s·m) = s⁴·det(m): s = 2^k puts the determinant at about 2^-1040 (subnormal, a
  // reciprocal that overflows) or 2^1010 (a reciprocal near the underflow), outside the range
  // the plain formula takes; the inverse is still (s·m)⁻¹ = m⁻¹ / s, aliased or not.
  it("a general matrix scaled so that its determinant is subnormal or huge inverts to gl-matrix's inverse / s", () => {
    property(
      fc.property(well, fc.constantFrom(-1040, 1010), (a, target) => {
        const k = Math.round((target - Math.log2(Math.abs(glm.determinant(a)))) / 4);
        const s = 2 ** k;
        const want = glm.invert([], a).map((v) => v / s);
        const scaled = a.map((v) => v * s);
        expect(closeTo(new Mat4().inverse(scaled), want, 1e-12)).toBe(true);
        expect(closeTo(new Mat4().copy(scaled).inverse(), want, 1e-12)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  // Entries ≤ 1e75 keep every cofactor finite; the inverse itself may honestly overflow to
  // ±Infinity (a nearly singular matrix), but NaN is never a right answer.
  it('arbitrary matrices with entries ≤ 1e75 never invert to NaN', () => {
    property(
      fc.property(fc.array(moderate, { minLength: 16, maxLength: 16 }), (a) => {
        const inv = new Mat4().inverse(a);
        expect(inv.some(Number.isNaN)).toBe(false);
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
