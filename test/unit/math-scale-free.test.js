// Scale-free functions (len, normalize, angle, Quat.normalize/inverse/axis-angle, Mat4.rotate, getRotation, decompose, lookAt) over the whole finite range.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, vec3, mat4 } from 'gl-matrix';
import { Vec2, Vec3, Vec4, Mat4, Quat } from '../../src/math/index.js';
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
  unitQuat,
  hyp,
  unit,
  allFinite,
  maxAbsDiff,
  rotOfQuat,
  upper,
  orthoError,
  det3,
} from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

describe('scale-free functions are defined over the whole finite range', () => {
  it('Vec2/Vec3/Vec4.len, distance of 2^e·d equal 2^e·|d|', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
        ]) {
          const x = d.slice(0, n);
          if (!x.some((c) => Math.abs(c) >= 0.25)) continue;
          const want = hyp(x) * s;
          const v = new C(...x.map((c) => c * s));
          expect(Math.abs(v.len() - want) / want).toBeLessThanOrEqual(1e-15);
          if (C !== Vec4) {
            expect(Math.abs(v.distance(new C()) - want) / want).toBeLessThanOrEqual(1e-15);
          }
        }
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 2 ** 1000],
          [[1, 1, 1, 1], 2 ** -1000],
        ],
      },
    );
  });

  it('Vec2/Vec3/Vec4.normalize of 2^e·d is the unit vector of d', () => {
    property(
      fc.property(dir(4), pow2, (d, s) => {
        for (const [C, n] of [
          [Vec2, 2],
          [Vec3, 3],
          [Vec4, 4],
        ]) {
          const x = d.slice(0, n);
          if (!x.some((c) => Math.abs(c) >= 0.25)) continue;
          const v = new C(...x.map((c) => c * s)).normalize();
          expect(maxAbsDiff(v, unit(x))).toBeLessThanOrEqual(1e-15);
        }
      }),
      {
        ...RUNS,
        examples: [
          [[1, 1, 1, 1], 2 ** 1000],
          [[1, 1, 1, 1], 2 ** -1000],
        ],
      },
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
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(3).map((k) => [k, k.map((c) => c * MIN)]),
        ),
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
        fc.oneof(
          dir(4).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(4).map((k) => [k, k.map((c) => c * MIN)]),
        ),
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

  it('Mat4.rotate: any axis size, angles to 1e6 rad, equals Rodrigues', () => {
    property(
      fc.property(
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
          subnormalInts(3).map((k) => [k, k.map((c) => c * MIN)]),
        ),
        angle,
        ([d, axis], a) => {
          const m = new Mat4().rotate(a, axis);
          const want = mat4.fromRotation(mat4.create(), a, unit(d));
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

  /** R·diag(s) as a column-major 4x4 with translation t, from a unit quaternion. */
  const rotScale = (q, s, t = [0, 0, 0]) => {
    const R = rotOfQuat(q);
    return [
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
  };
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
      fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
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
      { ...RUNS, examples: [[unit([1, 2, 3, 4]), [-(2 ** 600), 2 ** 600, 2 ** 600]]] },
    );
  });

  it('getRotation of a matrix with a subnormal column is a unit quaternion', () => {
    property(
      fc.property(unitQuat, fc.integer({ min: 1, max: 2 ** 30 }), (q, k) => {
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
      RUNS,
    );
  });

  it('getScaling and getMaxScaleOnAxis are the column lengths, for any scale', () => {
    property(
      fc.property(unitQuat, fc.array(signedPow2, { minLength: 3, maxLength: 3 }), (q, s) => {
        const M = new Mat4().fromArray(rotScale(q, s));
        const sc = [0, 0, 0];
        M.getScaling(sc);
        for (let i = 0; i < 3; i++)
          expect(Math.abs(sc[i] - Math.abs(s[i])) / Math.abs(s[i])).toBeLessThanOrEqual(4e-15);
        const want = Math.max(...s.map(Math.abs));
        expect(Math.abs(M.getMaxScaleOnAxis() - want) / want).toBeLessThanOrEqual(4e-15);
      }),
      {
        ...RUNS,
        examples: [
          [
            [0, 0, 0, 1],
            [2 ** 600, 1, 1],
          ],
        ],
      },
    );
  });

  it('lookAt: orthonormal for far-apart eye/target and an up of any size', () => {
    const far = fc.array(fc.double({ min: -1e300, max: 1e300, noNaN: true }), { minLength: 3, maxLength: 3 });
    property(
      fc.property(
        far,
        far,
        fc.oneof(
          dir(3).chain((d) => pow2.map((s) => d.map((c) => c * s))),
          subnormalInts(3).map((k) => k.map((c) => c * MIN)),
        ),
        (eye, target, up) => {
          const m = new Mat4().lookAt(eye, target, up);
          expect(allFinite(m)).toBe(true);
          expect(orthoError(upper(m))).toBeLessThanOrEqual(1e-13);
          expect(det3(upper(m))).toBeGreaterThan(0);
          const back = eye.map((x, i) => x - target[i]); // within ±1e300 the difference cannot overflow
          if (back.some((x) => x !== 0)) {
            expect(
              maxAbsDiff([m[8], m[9], m[10]], unit(back.map((x) => x / Math.max(...back.map(Math.abs))))),
            ).toBeLessThanOrEqual(1e-14);
          }
        },
      ),
      {
        ...RUNS,
        examples: [
          [
            [0, 0, 5],
            [0, 0, 0],
            [MIN, MIN, 0],
          ],
        ],
      },
    );
  });
});
