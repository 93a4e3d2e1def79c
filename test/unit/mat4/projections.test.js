// Mat4.fromPerspective (fov in radians), fromOrthogonal and lookAt against gl-matrix and OGL,
// with lookAt's degenerate cases; and the same functions over extreme near, far, bounds and up
// vectors (finite, orthonormal, near plane to -1 and far plane to +1).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix, mat4 as glm } from 'gl-matrix';
import * as OGL from 'ogl';
import { Mat4 } from '../../../src/math/Mat4.js';
import { closeTo, num, vec3, nonZeroVec3 } from '../helpers/matchers.js';
import {
  MIN,
  RUNS as EXTREME_RUNS,
  pow2,
  dir,
  subnormalInts,
  unit,
  allFinite,
  maxAbsDiff,
  upper,
  orthoError,
  det3,
} from '../helpers/extremes.js';
import { rowsOf } from '../../oracles.js';

glMatrix.setMatrixArrayType(Array); // float64 oracle

const RUNS = { numRuns: 2000 };

describe('Mat4 projections and lookAt', () => {
  it('fromPerspective (fov in radians) matches gl-matrix and OGL; far = Infinity', () => {
    property(
      fc.property(
        fc.double({ min: 0.1, max: 3, noNaN: true }),
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        fc.double({ min: 0.01, max: 1, noNaN: true }),
        fc.double({ min: 2, max: 1000, noNaN: true }),
        (fov, aspect, near, far) => {
          const m = new Mat4().fromPerspective({ fov, aspect, near, far });
          expect(closeTo(m, glm.perspective([], fov, aspect, near, far))).toBe(true);
          expect(closeTo(m, new OGL.Mat4().fromPerspective({ fov, aspect, near, far }))).toBe(true);
          const inf = new Mat4().fromPerspective({ fov, aspect, near, far: Infinity });
          expect(closeTo(inf, glm.perspective([], fov, aspect, near, Infinity))).toBe(true);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('fromOrthogonal matches gl-matrix ortho', () => {
    property(
      fc.property(num(), num(), num(), fc.double({ min: 0.1, max: 5, noNaN: true }), (l, b, n, size) => {
        const o = { left: l, right: l + size, bottom: b, top: b + 2 * size, near: n, far: n + 3 * size };
        const want = glm.ortho([], o.left, o.right, o.bottom, o.top, o.near, o.far);
        expect(closeTo(new Mat4().fromOrthogonal(o), want, 1e-10)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });

  it('lookAt is gl-matrix targetTo (and OGL lookAt); degenerate cases stay orthonormal', () => {
    property(
      fc.property(vec3(), nonZeroVec3(), nonZeroVec3(), (eye, d, up) => {
        const target = [eye[0] + d[0], eye[1] + d[1], eye[2] + d[2]];
        const c = Math.hypot(
          d[1] * up[2] - d[2] * up[1],
          d[2] * up[0] - d[0] * up[2],
          d[0] * up[1] - d[1] * up[0],
        );
        fc.pre(c > 1e-3 * Math.hypot(...d) * Math.hypot(...up));
        const m = new Mat4().lookAt(eye, target, up);
        expect(closeTo(m, glm.targetTo([], eye, target, up), 1e-9)).toBe(true);
        expect(closeTo(m, new OGL.Mat4().lookAt(eye, target, up), 1e-9)).toBe(true);
      }),
      RUNS,
    );
    const orthonormal = (m) => {
      const R = rowsOf(m);
      const RtR = [0, 1, 2].map((i) =>
        [0, 1, 2].map((j) => R[0][i] * R[0][j] + R[1][i] * R[1][j] + R[2][i] * R[2][j]),
      );
      return (
        closeTo(RtR.flat(), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12) &&
        Math.abs(new Mat4().copy(m).determinant() - 1) < 1e-12
      );
    };
    for (const up of [
      [0, 1, 0],
      [0, -3, 0],
    ]) {
      const m = new Mat4().lookAt([0, 5, 0], [0, 0, 0], up); // up parallel to the view direction
      expect(m.every(Number.isFinite)).toBe(true);
      expect(orthonormal(m)).toBe(true);
      expect([m[8], m[9], m[10]]).toEqual([0, 1, 0]);
    }
    const same = new Mat4().lookAt([1, 2, 3], [1, 2, 3], [0, 1, 0]); // eye = target
    expect(orthonormal(same)).toBe(true);
    expect([same[12], same[13], same[14]]).toEqual([1, 2, 3]);
  });
});

describe('Mat4 projections and lookAt over extreme values', () => {
  it('fromPerspective for 0 < near < far ≤ 1e300 is finite and maps near to -1, far to +1', () => {
    property(
      fc.property(
        fc.double({ min: 1e-6, max: Math.PI - 1e-6, noNaN: true }),
        fc.double({ min: 1e-6, max: 1e6, noNaN: true }),
        fc.integer({ min: -300, max: 299 }),
        fc.integer({ min: 1, max: 300 }),
        (fov, aspect, ne, span) => {
          const near = 10 ** ne;
          const far = 10 ** Math.min(300, ne + span);
          const m = new Mat4().fromPerspective({ fov, aspect, near, far });
          expect(allFinite(m)).toBe(true);
          // z_ndc(d) = (m10·(-d) + m14) / d for a point at distance d in front of the camera.
          const ndc = (d) => (m[10] * -d + m[14]) / d;
          expect(ndc(near)).toBeCloseTo(-1, 9);
          expect(ndc(far)).toBeCloseTo(1, 6);
        },
      ),
      { ...EXTREME_RUNS, examples: [[1, 1, 299, 1]] },
    );
  });

  it('fromPerspective with far = Infinity and fromOrthogonal within ±1e300 are finite', () => {
    property(
      fc.property(
        fc.double({ min: 1e-300, max: 1e300, noNaN: true }),
        fc.array(fc.double({ min: -1e300, max: 1e300, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (near, b) => {
          expect(allFinite(new Mat4().fromPerspective({ fov: 1, aspect: 1.5, near, far: Infinity }))).toBe(
            true,
          );
          const [left, right, bottom, top, n, f] = b;
          // 2/(right - left) and friends must be representable: differences of at least 2^-1020.
          if (Math.abs(right - left) < 1e-300 || Math.abs(top - bottom) < 1e-300 || Math.abs(f - n) < 1e-300)
            return;
          const m = new Mat4().fromOrthogonal({ left, right, bottom, top, near: n, far: f });
          expect(allFinite(m)).toBe(true);
          const o = glm.ortho([], left, right, bottom, top, n, f);
          expect(maxAbsDiff(m, o)).toBeLessThanOrEqual(1e-12 * Math.max(1, ...Array.from(o, Math.abs)));
        },
      ),
      EXTREME_RUNS,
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
        ...EXTREME_RUNS,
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
