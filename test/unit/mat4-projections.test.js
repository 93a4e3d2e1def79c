// Mat4.fromPerspective / fromOrthogonal over extreme near, far and bounds.
// Generators and closed forms: test/unit/helpers/extremes.js; what "defined" means per kind of
// function: the header of test/unit/math-copies.test.js.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { glMatrix, mat4 } from 'gl-matrix';
import { Mat4 } from '../../src/math/index.js';
import { RUNS, allFinite, maxAbsDiff } from './helpers/extremes.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

describe('projections', () => {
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
      { ...RUNS, examples: [[1, 1, 299, 1]] },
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
          const o = mat4.ortho(mat4.create(), left, right, bottom, top, n, f);
          expect(maxAbsDiff(m, o)).toBeLessThanOrEqual(1e-12 * Math.max(1, ...Array.from(o, Math.abs)));
        },
      ),
      RUNS,
    );
  });
});
