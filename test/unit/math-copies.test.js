// Math under fuzz, organised by property across the classes (this file, math-arithmetic,
// math-scale-free, math-errors, conventions-extremes; Mat4's own in test/unit/mat4/ and Mat3's
// in mat3.test.js): fast-check over every public function of src/math with extreme finite
// values (±1e-300, ±1e300, -0, subnormals down to Number.MIN_VALUE, powers of two from
// 2^-1000 to 2^1000), angles up to 1e6 rad (and 1e300 rad), and non-orthonormal matrices
// (extreme and mirrored scale, shear, arbitrary entries) fed to eulerFromMat4, Euler,
// Mat4.getRotation and decompose; plus the documented errors for non-finite input.
//
// What "defined" means, per kind of function (finite input throughout):
// - Copies and setters (set, copy, fromArray, toArray, clone, identity, negate, conjugate,
//   transpose, equals, order): defined everywhere; values come back bit-for-bit, -0 included.
// - Inner-loop arithmetic (add, sub, multiply, divide, scale, dot, cross, lerp, smoothLerp,
//   applyMatrix3/4, scaleRotateMatrix4, applyQuaternion, squaredLen, squaredDistance,
//   Mat3/Mat4 multiply, premultiply, add, sub, multiplyScalar, translate, scale, determinant,
//   Quat multiply/dot): the style guide says these do not validate; they are defined where
//   no intermediate product overflows, tested with |x| ≤ 1e75 (four factors stay below
//   1e300) against gl-matrix; beyond that IEEE overflow to ±Infinity is the documented result.
// - Scale-free functions, whose exact result is representable for any finite non-zero
//   input (len, distance, normalize, Vec3.angle, Quat.normalize, Quat.inverse, fromAxisAngle,
//   toAxisAngle, Mat4.rotate, getScaling, getMaxScaleOnAxis, getRotation, decompose,
//   eulerFromQuat, eulerFromMat4, lookAt): defined over the whole finite range, so a vector
//   of 2^1000 or 2^-1000 must normalise to the same unit vector as its mantissa does, and a
//   subnormal one with integer ratios (k·MIN_VALUE) to the exact unit vector of those ratios.
// - Inverses (Mat3/Mat4 inverse, getNormalMatrix): defined when the determinant is a
//   non-zero finite float64 (subnormal included) and the inverse is representable; a zero
//   or non-finite determinant gives the documented zero matrix — never NaN or Infinity.
// - Angles (quatFromEuler, mat4FromEuler, Quat.fromEuler/rotateX/Y/Z, Mat3.rotate,
//   Mat4.rotate, Euler.reorder, isGimbalLocked): any finite angle; up to 1e6 rad the result
//   must match the product of elementary rotations built in this file to 1e-12, and for
//   any angle it must be a rotation (unit quaternion / orthonormal matrix).
// - Projections: fromPerspective for 0 < near < far ≤ 1e300 (or Infinity) and fov in (0, π);
//   fromOrthogonal for bounds within ±1e300 that differ.
//
// Copies and setters of every math class keep any finite value bit for bit.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat4 } from 'gl-matrix';
import { Vec2, Vec3, Vec4, Mat3, Mat4, Quat, Euler, Color } from '../../src/math/index.js';
import { RUNS, QUICK, anyFinite, order } from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

describe('copies and setters keep every finite value bit for bit', () => {
  it('Vec2/Vec3/Vec4/Quat/Euler/Color: set, copy, fromArray, toArray, clone, equals', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 4, maxLength: 4 }), (a) => {
        const same = (x, n) =>
          Array.from(x)
            .slice(0, n)
            .every((v, i) => Object.is(v, a[i]));
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
          [Quat, 4],
          [Euler, 3],
          [Color, 3],
        ]) {
          const v = new C();
          if (C === Color) v.set(a[0], a[1], a[2]);
          else v.set(...a.slice(0, n));
          expect(same(v, n)).toBe(true);
          expect(same(new C().copy(v), n)).toBe(true);
          expect(same(v.clone(), n)).toBe(true);
          if (C !== Color) {
            expect(same(v.toArray(new Float64Array(n)), n)).toBe(true);
            expect(same(new C().fromArray([...a]), n)).toBe(true);
            expect(v.equals(v.clone())).toBe(true);
          }
        }
      }),
      RUNS,
    );
  });

  it('Mat3/Mat4: set, copy, fromArray, toArray, clone, transpose twice, identity', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 16, maxLength: 16 }), (a) => {
        for (const [C, n] of [
          [Mat3, 9],
          [Mat4, 16],
        ]) {
          const m = new C().fromArray(a);
          expect(Array.from(m).every((v, i) => Object.is(v, a[i]))).toBe(true);
          expect(m.clone().equals(m)).toBe(true);
          expect(new C().copy(m).transpose().transpose().equals(m)).toBe(true);
          expect(Array.from(m.toArray(new Float64Array(n))).every((v, i) => Object.is(v, a[i]))).toBe(true);
          expect(Array.from(new C().identity())).toEqual(
            n === 9 ? [1, 0, 0, 0, 1, 0, 0, 0, 1] : Array.from(mat4.create()),
          );
        }
      }),
      QUICK,
    );
  });

  it('negate, conjugate and Vec inverse are exact; Euler order is kept', () => {
    property(
      fc.property(fc.array(anyFinite, { minLength: 4, maxLength: 4 }), order, (a, o) => {
        expect(Array.from(new Vec3(...a.slice(0, 3)).negate())).toEqual(a.slice(0, 3).map((x) => -x));
        expect(Array.from(new Quat(...a).conjugate())).toEqual([-a[0], -a[1], -a[2], a[3]]);
        // 1/x is finite wherever |x| ≥ 2^-1024 (below that the reciprocal is not representable).
        const v = new Vec2(a[0], a[1]).inverse();
        for (let i = 0; i < 2; i++)
          if (Math.abs(a[i]) >= 2 ** -1023) expect(Number.isFinite(v[i])).toBe(true);
        const e = new Euler(a[0], a[1], a[2], o);
        expect(e.order).toBe(o);
        expect(Array.from(e)).toEqual(a.slice(0, 3));
      }),
      RUNS,
    );
  });
});
