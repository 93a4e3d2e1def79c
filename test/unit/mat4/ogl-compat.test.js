// Code written for OGL runs unchanged on gyrogl's Mat4: the same chain of calls (compose,
// translate, rotate, scale, multiply, setPosition, inverse, fromQuaternion) gives the same
// numbers as OGL 1.0.11. Where gyrogl differs on purpose: docs/differences-from-ogl.md.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import * as OGL from 'ogl';
import { Mat4 } from '../../../src/math/Mat4.js';
import { Quat } from '../../../src/math/Quat.js';
import { closeTo, vec3, nonZeroVec3, unitQuat, angle, posScale } from '../helpers/matchers.js';

describe('Mat4 runs OGL code unchanged', () => {
  it('the same chain of calls on OGL and gyrogl gives the same numbers', () => {
    property(
      fc.property(
        unitQuat(),
        vec3(),
        nonZeroVec3(),
        angle(),
        fc.tuple(posScale(), posScale(), posScale()),
        (q, p, axis, rad, s) => {
          const run = (M, Q) => {
            const m = new M().compose(new Q(...q), p, s);
            const n = new M().translate(p).rotate(rad, axis).scale(s).multiply(m);
            n.setPosition([1, 2, 3]);
            const inv = new M().inverse(n);
            const r = new M().fromQuaternion(new Q(...q)).multiply(inv, r0(M));
            return [...n, ...inv, ...r, n.determinant(), n.getMaxScaleOnAxis()];
          };
          const r0 = (M) => new M().translate([0.5, 0.25, -1]);
          const a = run(Mat4, Quat);
          const b = run(OGL.Mat4, OGL.Quat);
          expect(closeTo(a, b, 1e-8)).toBe(true);
        },
      ),
      { numRuns: 500 },
    );
  });
});
