// Mat4 products against gl-matrix (float64): multiply and premultiply for every aliasing,
// multiply by a number, add, sub, determinant, transpose; and the fast product of affine
// matrices (last row 0 0 0 1) with its boundary. Inner-loop arithmetic with entries up to 1e75
// for every class: test/unit/math-arithmetic.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import { Mat4 } from '../../../src/math/Mat4.js';
import { closeTo, expectAliasedOperands, num, mat4 as arbMat4 } from '../helpers/matchers.js';
import { affine, nearAffine } from '../helpers/matrices.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

describe('Mat4 products (gl-matrix oracle)', () => {
  it('multiply(a, b) for every aliasing, returns this, inputs untouched', () => {
    property(
      fc.property(arbMat4(), arbMat4(), (a, b) => {
        const want = glm.multiply([], a, b);
        const out = new Mat4();
        const A = new Mat4().copy(a);
        const B = new Mat4().copy(b);
        expect(out.multiply(A, B)).toBe(out);
        expect(closeTo(out, want)).toBe(true);
        expect([...A]).toEqual(a);
        expect([...B]).toEqual(b);
        // out === a, out === b
        expectAliasedOperands((v) => new Mat4().copy(v), 'multiply', a, b, want);
        // out === a === b
        const S = new Mat4().copy(a);
        expect(closeTo(S.multiply(S, S), glm.multiply([], a, a))).toBe(true);
        // premultiply: this = m · this
        expect(closeTo(new Mat4().copy(b).premultiply(a), want)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('multiply(number) scales all elements; add / sub', () => {
    property(
      fc.property(arbMat4(), arbMat4(), num(), (a, b, s) => {
        expect(closeTo(new Mat4().copy(a).multiply(s), glm.multiplyScalar([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).add(b), glm.add([], a, b))).toBe(true);
        expect(closeTo(new Mat4().add(a, b), glm.add([], a, b))).toBe(true);
        expect(closeTo(new Mat4().copy(a).sub(b), glm.subtract([], a, b))).toBe(true);
        expect(closeTo(new Mat4().sub(a, b), glm.subtract([], a, b))).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('determinant and transpose (aliased and not)', () => {
    property(
      fc.property(arbMat4(), (a) => {
        const A = new Mat4().copy(a);
        expect(Math.abs(A.determinant() - glm.determinant(a))).toBeLessThan(
          1e-9 * Math.max(1, Math.abs(glm.determinant(a))),
        );
        expect([...new Mat4().transpose(A)]).toEqual(glm.transpose([], a));
        expect([...A]).toEqual(a);
        expect([...new Mat4().copy(a).transpose()]).toEqual(glm.transpose([], a));
      }),
      { numRuns: 1000 },
    );
  });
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
