// Scale-free functions of vectors and quaternions (len, normalize, angle, Quat.normalize/inverse/axis-angle) over the whole finite range.
// Mat4's (rotate, getRotation, decompose, getScaling, lookAt): test/unit/mat4/.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, vec3, mat4 } from 'gl-matrix';
import { Vec2, Vec3, Vec4, Quat } from '../../src/math/index.js';
import {
  MIN,
  anySize,
  RUNS,
  pow2,
  dir,
  subnormalInts,
  angle,
  unitQuat,
  hyp,
  unit,
  allFinite,
  maxAbsDiff,
} from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

describe('scale-free functions are defined over the whole finite range', () => {
  /** Vec2, Vec3 and Vec4 with the first 2, 3, 4 components of d (when those still give a direction). */
  const vectorsOf = (d) =>
    [
      [Vec2, d.slice(0, 2)],
      [Vec3, d.slice(0, 3)],
      [Vec4, d.slice(0, 4)],
    ].filter(([, x]) => x.some((c) => Math.abs(c) >= 0.25));
  /** The runs of a (direction, 2^e) property, with both ends of the exponent range among them. */
  const AT_THE_EXTREMES = {
    ...RUNS,
    examples: [
      [[1, 1, 1, 1], 2 ** 1000],
      [[1, 1, 1, 1], 2 ** -1000],
    ],
  };

  it('Vec2/Vec3/Vec4.len, distance of 2^e·d equal 2^e·|d|', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, x] of vectorsOf(d)) {
          const want = hyp(x) * s;
          const v = new C(...x.map((c) => c * s));
          expect(Math.abs(v.len() - want) / want).toBeLessThanOrEqual(1e-15);
          if (C !== Vec4) {
            expect(Math.abs(v.distance(new C()) - want) / want).toBeLessThanOrEqual(1e-15);
          }
        }
      }),
      AT_THE_EXTREMES,
    );
  });

  it('Vec2/Vec3/Vec4.normalize of 2^e·d is the unit vector of d', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, x] of vectorsOf(d)) {
          const v = new C(...x.map((c) => c * s)).normalize();
          expect(maxAbsDiff(v, unit(x))).toBeLessThanOrEqual(1e-15);
        }
      }),
      AT_THE_EXTREMES,
    );
  });

  it('normalize of subnormal k·MIN vectors is the unit vector of k', () => {
    property(
      fc.property(subnormalInts(3), (k) => {
        const v = new Vec3(...k.map((x) => x * MIN)).normalize();
        expect(maxAbsDiff(v, unit(k))).toBeLessThanOrEqual(1e-15);
      }),
      { ...RUNS, examples: [[[3, 4, 0]]] },
    );
  });

  it('normalize keeps a zero vector zero (both signs of zero)', () => {
    expect(Array.from(new Vec3(0, -0, 0).normalize())).toEqual([0, -0, 0]);
    expect(Array.from(new Vec2(-0, 0).normalize())).toEqual([-0, 0]);
    expect(Array.from(new Vec4(0, 0, 0, 0).normalize())).toEqual([0, 0, 0, 0]);
  });

  it('Vec3.transformDirection of a 2^e direction is unit', () => {
    property(
      fc.property(dir(3), pow2, unitQuat, (d, s, q) => {
        const m = mat4.fromQuat(mat4.create(), q);
        const v = new Vec3(...d.map((c) => c * s)).transformDirection(m);
        expect(maxAbsDiff(v, vec3.transformQuat(vec3.create(), unit(d), q))).toBeLessThanOrEqual(1e-14);
      }),
      { ...RUNS, examples: [[[1, 1, 1], 2 ** 1000, [0, 0, 0, 1]]] },
    );
  });

  it('Vec3.angle of 2^e1·a and 2^e2·b is the angle of a and b', () => {
    property(
      fc.property(dir(3), dir(3), pow2, pow2, (a, b, s1, s2) => {
        const c = vec3.cross(vec3.create(), a, b);
        const want = Math.atan2(hyp(Array.from(c)), vec3.dot(a, b));
        const got = new Vec3(...a.map((x) => x * s1)).angle(b.map((x) => x * s2));
        expect(Math.abs(got - want)).toBeLessThanOrEqual(1e-14);
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 0], [1, 1, 0], 2 ** 1000, 2 ** 1000],
          [[1, 0, 0], [0, 1, 0], 2 ** -700, 2 ** -700],
        ],
      },
    );
  });

  it('Quat.normalize of 2^e·d is the unit quaternion of d; zero gives the identity', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        const q = new Quat(...d.map((c) => c * s)).normalize();
        expect(maxAbsDiff(q, unit(d))).toBeLessThanOrEqual(1e-15);
        expect(
          Math.abs(new Quat(...d.map((c) => c * s)).len() - hyp(d) * s) / (hyp(d) * s),
        ).toBeLessThanOrEqual(1e-15);
      }),
      { ...RUNS, examples: [[[1, 1, 1, 1], 2 ** 1000]] },
    );
    expect(Array.from(new Quat(0, 0, 0, 0).normalize())).toEqual([0, 0, 0, 1]);
  });

  it('Quat.inverse of 2^e·d: q·q⁻¹ = 1', () => {
    property(
      fc.property(dir(4), fc.integer({ min: -1000, max: 1000 }), (d, e) => {
        const q = new Quat(...d.map((c) => c * 2 ** e));
        const inv = new Quat().inverse(q);
        expect(allFinite(inv)).toBe(true);
        // Expected: conj(d) / |d|² · 2^-e, computed on the mantissa.
        const l2 = d.reduce((s, x) => s + x * x, 0);
        const want = [-d[0], -d[1], -d[2], d[3]].map((x) => (x / l2) * 2 ** -e);
        expect(
          maxAbsDiff(
            inv.map((x) => x * 2 ** e),
            want.map((x) => x * 2 ** e),
          ),
        ).toBeLessThanOrEqual(1e-14);
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 1000],
          [[1, 1, 1, 1], -1000],
        ],
      },
    );
    expect(Array.from(new Quat(0, 0, 0, 0).inverse())).toEqual([-0, -0, -0, 0]);
  });

  it('Quat.fromAxisAngle with an axis of any size, subnormal included', () => {
    property(
      fc.property(
        anySize(3),
        angle,
        ([d, axis], a) => {
          const q = new Quat().fromAxisAngle(axis, a);
          const u = unit(d);
          const want = [...u.map((c) => c * Math.sin(a / 2)), Math.cos(a / 2)];
          expect(maxAbsDiff(q, want)).toBeLessThanOrEqual(1e-15);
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

  it('Quat.toAxisAngle of any finite quaternion: unit axis, angle in [0, π]', () => {
    property(
      fc.property(
        anySize(4),
        ([d, q]) => {
          const axis = [0, 0, 0];
          const a = new Quat(...q).toAxisAngle(axis);
          expect(a).toBeGreaterThanOrEqual(0);
          expect(a).toBeLessThanOrEqual(Math.PI);
          const v = d.slice(0, 3);
          if (v.every((c) => c === 0)) {
            expect(axis).toEqual([1, 0, 0]);
            return;
          }
          const sign = d[3] < 0 ? -1 : 1;
          expect(
            maxAbsDiff(
              axis,
              unit(v).map((c) => c * sign),
            ),
          ).toBeLessThanOrEqual(1e-15);
          expect(Math.abs(a - 2 * Math.atan2(hyp(v), Math.abs(d[3])))).toBeLessThanOrEqual(1e-14);
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [
              [1, 1, 0, 1],
              [MIN, MIN, 0, MIN],
            ],
          ],
        ],
      },
    );
  });
});
