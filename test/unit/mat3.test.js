import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat3 as glm3, mat4 as glm4 } from 'gl-matrix';
import * as OGL from 'ogl';
import { Mat3 } from '../../src/math/Mat3.js';
import { closeTo, expectAliasedOperands, num, vec3, unitQuat, mat3 as arbMat3, angle, posScale } from './helpers/matchers.js';
import { quatMatrix, rowsOf } from '../oracles.js';
import {
  QUICK,
  moderate,
  itInvertsAcrossScales,
  allFinite,
  maxAbsDiff,
  rotScale,
  inverseRow,
  upper,
} from './helpers/extremes.js';

glMatrix.setMatrixArrayType(Array);

const RUNS = { numRuns: 2000 };
const vec2 = () => fc.tuple(num(), num());
// Well-conditioned 3x3: diagonally dominant.
const well = fc.array(num(1), { minLength: 9, maxLength: 9 }).map((e) => {
  for (let i = 0; i < 9; i += 4) e[i] += e[i] < 0 ? -3 : 3;
  return e;
});

describe('Mat3', () => {
  it('identity by default, column-major, set/copy/fromArray/toArray/clone/equals', () => {
    expect([...new Mat3()]).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const v = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    expect([...new Mat3(...v)]).toEqual(v);
    expect([...new Mat3().set(...v)]).toEqual(v);
    expect([...new Mat3().set(v)]).toEqual(v);
    expect([...new Mat3().copy(v)]).toEqual(v);
    expect([...new Mat3().fromArray([0, ...v], 1)]).toEqual(v);
    expect(new Mat3(...v).toArray([0], 1)).toEqual([0, ...v]);
    expect(new Mat3(...v).clone().equals(v)).toBe(true);
    expect([...new Mat3().identity()]).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect([...new Mat3().fromBasis([1, 2, 3], [4, 5, 6], [7, 8, 9])]).toEqual(v);
    expect(new Mat3().slice()).not.toBeInstanceOf(Mat3);
  });

  it('multiply / premultiply for every aliasing (gl-matrix)', () => {
    property(
      fc.property(arbMat3(), arbMat3(), num(), (a, b, s) => {
        const want = glm3.multiply([], a, b);
        const A = new Mat3(...a);
        const B = new Mat3(...b);
        const out = new Mat3();
        expect(out.multiply(A, B)).toBe(out);
        expect(closeTo(out, want)).toBe(true);
        expect([...A, ...B]).toEqual([...a, ...b]);
        expectAliasedOperands((v) => new Mat3(...v), 'multiply', a, b, want);
        const S = new Mat3(...a);
        expect(closeTo(S.multiply(S, S), glm3.multiply([], a, a))).toBe(true);
        expect(closeTo(new Mat3(...b).premultiply(a), want)).toBe(true);
        expect(closeTo(new Mat3(...a).multiply(s), glm3.multiplyScalar([], a, s))).toBe(true);
        expect(closeTo(new Mat3().add(a, b), glm3.add([], a, b))).toBe(true);
        expect(closeTo(new Mat3(...a).sub(b), glm3.subtract([], a, b))).toBe(true);
      }),
      RUNS,
    );
  });

  it('inverse / invert / transpose / determinant, aliased and not (gl-matrix)', () => {
    property(
      fc.property(well, (a) => {
        const A = new Mat3(...a);
        expect(closeTo(new Mat3().inverse(A), glm3.invert([], a), 1e-10)).toBe(true);
        expect(closeTo(new Mat3(...a).inverse(), glm3.invert([], a), 1e-10)).toBe(true);
        expect(closeTo(new Mat3(...a).invert(), glm3.invert([], a), 1e-10)).toBe(true);
        expect(
          closeTo(new Mat3().multiply(A, new Mat3().inverse(A)), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12),
        ).toBe(true);
        expect([...new Mat3().transpose(A)]).toEqual(glm3.transpose([], a));
        expect([...new Mat3(...a).transpose()]).toEqual(glm3.transpose([], a));
        expect(A.determinant()).toBeCloseTo(glm3.determinant(a), 10);
        expect([...A]).toEqual(a);
      }),
      RUNS,
    );
  });

  it('inverse of a singular or non-finite matrix is the zero matrix, never the stale one', () => {
    for (const s of [[1, 2, 3, 2, 4, 6, 0, 0, 1], new Array(9).fill(0), [1, 0, 0, 0, NaN, 0, 0, 0, 1]]) {
      expect([...new Mat3().fill(7).inverse(s)]).toEqual(new Array(9).fill(0));
      expect([
        ...new Mat3()
          .fill(7)
          .getNormalMatrix([...s.slice(0, 3), 0, ...s.slice(3, 6), 0, ...s.slice(6), 0, 0, 0, 0, 1]),
      ]).toEqual(new Array(9).fill(0));
    }
  });

  it('2D translate / rotate / scale with m = this and a separate m (gl-matrix)', () => {
    property(
      fc.property(arbMat3(), vec2(), angle(), vec2(), (a, t, r, s) => {
        const A = new Mat3(...a);
        expect(closeTo(new Mat3().translate(t, A), glm3.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat3(...a).translate(t), glm3.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat3().rotate(r, A), glm3.rotate([], a, r), 1e-12)).toBe(true);
        expect(closeTo(new Mat3(...a).rotate(r), glm3.rotate([], a, r), 1e-12)).toBe(true);
        expect(closeTo(new Mat3().scale(s, A), glm3.scale([], a, s))).toBe(true);
        expect(closeTo(new Mat3(...a).scale(s), glm3.scale([], a, s))).toBe(true);
        expect([...A]).toEqual(a);
      }),
      RUNS,
    );
  });

  it('fromQuaternion is docs/lesson.md#quaternion-matrix; fromMatrix4; getNormalMatrix = gl-matrix normalFromMat4', () => {
    property(
      fc.property(unitQuat(), vec3(), fc.tuple(posScale(), posScale(), posScale()), (q, p, s) => {
        const m = new Mat3().fromQuaternion(q);
        expect(closeTo(rowsOf(m, 3).flat(), quatMatrix(q).flat())).toBe(true);
        expect(closeTo(m, glm3.fromQuat([], q))).toBe(true);
        const m4 = glm4.fromRotationTranslationScale([], q, p, s);
        expect([...new Mat3().fromMatrix4(m4)]).toEqual(glm3.fromMat4([], m4));
        expect(closeTo(new Mat3().getNormalMatrix(m4), glm3.normalFromMat4([], m4), 1e-10)).toBe(true);
      }),
      RUNS,
    );
  });

  it("OGL's Mat3 methods give OGL's numbers", () => {
    property(
      fc.property(well, vec2(), angle(), unitQuat(), (a, t, r, q) => {
        const m4 = glm4.fromRotationTranslationScale([], q, [1, 2, 3], [2, 3, 4]);
        const run = (M) => [
          ...new M(...a).translate(t).rotate(r).scale(t),
          ...new M().inverse(new M(...a)),
          ...new M().fromQuaternion(q),
          ...new M().fromMatrix4(m4),
          ...new M().getNormalMatrix(m4),
          ...new M().multiply(new M(...a), new M().fromQuaternion(q)),
        ];
        expect(closeTo(run(Mat3), run(OGL.Mat3), 1e-10)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});

describe('Mat3.inverse and getNormalMatrix are finite, and right when the determinant is representable', () => {
  /** `tol`: relative accuracy expected (a subnormal determinant carries fewer bits). */
  const closedFormInverse =
    (tol) =>
    ([q, e, t]) => {
      const s = e.map((k) => 2 ** k);
      const M = rotScale(q, s, t);
      const inv3 = new Mat3().inverse(upper(M));
      const nm = new Mat3().getNormalMatrix(M);
      expect(allFinite(inv3)).toBe(true);
      expect(allFinite(nm)).toBe(true);
      // (R·S)⁻¹ = S⁻¹·Rᵀ: compare row by row, relative to 1/s_i.
      for (let i = 0; i < 3; i++) {
        const wantRow = inverseRow(q, s, i);
        expect(maxAbsDiff([inv3[i], inv3[3 + i], inv3[6 + i]], wantRow) * s[i]).toBeLessThanOrEqual(tol);
        // The normal matrix is (M⁻¹)ᵀ: its column i is row i of M⁻¹.
        expect(maxAbsDiff([nm[3 * i], nm[3 * i + 1], nm[3 * i + 2]], wantRow) * s[i]).toBeLessThanOrEqual(
          tol,
        );
      }
    };

  itInvertsAcrossScales(closedFormInverse);

  it('a determinant that under- or overflows gives a finite result, never NaN', () => {
    for (const s of [1e-300, 1e-120, 1e120, 1e300]) {
      const M3 = new Mat3().scale([s, s]).multiply(new Mat3(s, 0, 0, 0, 1, 0, 0, 0, s));
      expect(allFinite(new Mat3().inverse(M3)), String(s)).toBe(true);
    }
  });

  // Entries ≤ 1e75 keep every cofactor finite; the inverse itself may honestly overflow to
  // ±Infinity (a nearly singular matrix), but NaN is never a right answer.
  it('arbitrary matrices with entries ≤ 1e75 never invert to NaN', () => {
    property(
      fc.property(fc.array(moderate, { minLength: 9, maxLength: 9 }), (a) => {
        expect(new Mat3().inverse(a).some(Number.isNaN)).toBe(false);
      }),
      {
        ...QUICK,
        examples: [[[4.7168991209119284e-14, 0, 0, 0, 0, -5.888991277050576e-64, 0, 0, 0]]],
      },
    );
  });
});
