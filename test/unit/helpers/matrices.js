// fast-check generators of 4x4 matrices shared by the Mat4 tests (test/unit/mat4/), built with
// gl-matrix in float64 so that the matrix under test never comes from the code under test.
import fc from 'fast-check';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import { num, vec3, unitQuat, posScale } from './matchers.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

/**
 * Invertible and well conditioned: diagonally dominant (Gershgorin: eigenvalues in [1, 7])
 * times a rotation-translation-scale.
 */
export const well = fc
  .tuple(fc.array(num(1), { minLength: 16, maxLength: 16 }), unitQuat(), vec3(), vec3(1))
  .map(([e, q, p, s]) => {
    for (let i = 0; i < 16; i += 5) e[i] += 4;
    const trs = glm.fromRotationTranslationScale(
      [],
      q,
      p,
      s.map((v) => (v < 0 ? v - 0.5 : v + 0.5)),
    );
    return glm.multiply([], trs, e);
  });

/** An affine TRS matrix (last row 0 0 0 1) built by gl-matrix, scales of either sign. */
export const affine = fc
  .tuple(unitQuat(), vec3(), fc.tuple(posScale(), posScale(), posScale()), fc.boolean())
  .map(([q, p, s, mirror]) => glm.fromRotationTranslationScale([], q, p, mirror ? [-s[0], s[1], s[2]] : s));

/** The same matrix with its last row moved off 0 0 0 1 by one entry. */
export const nearAffine = fc
  .tuple(affine, fc.integer({ min: 0, max: 3 }), fc.constantFrom(2 ** -52, -(2 ** -40), 1e-3))
  .map(([m, r, d]) => {
    const n = m.slice();
    n[4 * r + 3] += d;
    return n;
  });
