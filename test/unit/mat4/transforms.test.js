// Mat4.translate / rotate / scale against gl-matrix (float64), with the matrix given and with
// this; rotate's errors for a zero or non-finite axis; and rotate over the whole finite range
// (axes from subnormal to 2^1000, angles to 1e6 rad) against Rodrigues' formula.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import { Mat4 } from '../../../src/math/Mat4.js';
import { closeTo, vec3, nonZeroVec3, angle, mat4 as arbMat4 } from '../helpers/matchers.js';
import {
  MIN,
  anySize,
  RUNS,
  angle as extremeAngle,
  unit,
  maxAbsDiff,
  upper,
  orthoError,
} from '../helpers/extremes.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

describe('Mat4 transforms (gl-matrix oracle)', () => {
  it('translate / rotate / scale with m = this and with a separate m', () => {
    property(
      fc.property(arbMat4(), vec3(), nonZeroVec3(), angle(), vec3(), (a, t, axis, rad, s) => {
        const A = new Mat4().copy(a);
        expect(closeTo(new Mat4().translate(t, A), glm.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat4().copy(a).translate(t), glm.translate([], a, t))).toBe(true);
        expect(closeTo(new Mat4().rotate(rad, axis, A), glm.rotate([], a, rad, axis), 1e-10)).toBe(true);
        expect(closeTo(new Mat4().copy(a).rotate(rad, axis), glm.rotate([], a, rad, axis), 1e-10)).toBe(true);
        expect(closeTo(new Mat4().scale(s, A), glm.scale([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).scale(s), glm.scale([], a, s))).toBe(true);
        expect(closeTo(new Mat4().copy(a).scale(s[0]), glm.scale([], a, [s[0], s[0], s[0]]))).toBe(true);
        expect([...A]).toEqual(a);
      }),
      { numRuns: 1000 },
    );
  });

  it('rotate about a zero or non-finite axis throws a RangeError naming the axis', () => {
    expect(() => new Mat4().rotate(1, [0, 0, 0])).toThrow(RangeError);
    expect(() => new Mat4().rotate(1, [0, 0, 0])).toThrow(
      'Mat4.rotate: axis is (0, 0, 0), which has no direction; expected a non-zero vector',
    );
    expect(() => new Mat4().rotate(1, [NaN, 0, 1])).toThrow(RangeError);
    expect(() => new Mat4().rotate(1, [0, -0, 0])).toThrow(RangeError);
    for (const v of [NaN, Infinity, -Infinity]) {
      expect(() => new Mat4().rotate(1, [v, 0, 0])).toThrow(
        `Mat4.rotate: axis[0] is ${v}; expected a finite number`,
      );
      expect(() => new Mat4().rotate(1, [0, 1, v])).toThrow(RangeError);
    }
  });
});

describe('Mat4.rotate over the whole finite range', () => {
  it('any axis size (subnormal to 2^1000), angles to 1e6 rad: equals Rodrigues (gl-matrix fromRotation)', () => {
    property(
      fc.property(
        anySize(3),
        extremeAngle,
        ([d, axis], a) => {
          const m = new Mat4().rotate(a, axis);
          const want = glm.fromRotation([], a, unit(d));
          expect(maxAbsDiff(m, want)).toBeLessThanOrEqual(4e-15);
          expect(orthoError(upper(m))).toBeLessThanOrEqual(4e-15);
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [
              [1, 1, 0],
              [MIN, MIN, 0],
            ],
            1,
          ],
        ],
      },
    );
  });
});
