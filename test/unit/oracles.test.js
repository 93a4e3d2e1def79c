// The shared oracles (test/oracles.js) checked against each other and against gl-matrix: each
// closed form is an independent route to the same rotation, so a typo in one of them shows up
// here, not as a puzzling failure in a test of src/.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { glMatrix, mat4 as glm4, quat as glq } from 'gl-matrix';
import { property } from '../property.js';
import { angle, mat4 as arbMat4, nonZeroVec3, unitQuat } from './helpers/matchers.js';
import {
  Rx,
  Ry,
  Rz,
  AXIS,
  ELEMENTARY,
  EULER_SEQUENCES,
  affineRows,
  apply,
  axisAngleQuat,
  columnMajor,
  eulerMatrix,
  eulerQuat,
  hamilton,
  mat4Point,
  maxDiff,
  mul,
  mul4,
  quatMatrix,
  rodrigues,
  rowsOf,
  transpose,
  yxzMatrix,
} from '../oracles.js';

glMatrix.setMatrixArrayType(Array);
const I3 = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

describe('elementary rotations and products', () => {
  it('Rx, Ry, Rz turn the axes right-handedly: x to y about z, y to z about x, z to x about y', () => {
    const q = Math.PI / 2;
    expect(maxDiff([apply(Rz(q), AXIS.x)], [AXIS.y])).toBeLessThan(1e-16);
    expect(maxDiff([apply(Rx(q), AXIS.y)], [AXIS.z])).toBeLessThan(1e-16);
    expect(maxDiff([apply(Ry(q), AXIS.z)], [AXIS.x])).toBeLessThan(1e-16);
    expect(ELEMENTARY.X).toBe(Rx);
    expect(ELEMENTARY.y).toBe(Ry);
  });

  it('are orthonormal, and the YXZ matrix written out is Ry(a)·Rx(b)·Rz(g)', () => {
    property(
      fc.property(angle(), angle(), angle(), (a, b, g) => {
        const R = yxzMatrix(a, b, g);
        expect(maxDiff(R, mul(Ry(a), Rx(b), Rz(g)))).toBeLessThan(1e-15);
        expect(maxDiff(mul(R, transpose(R)), I3)).toBeLessThan(1e-15);
        expect(maxDiff(eulerMatrix([a, b, g], 'YXZ'), R)).toBeLessThan(1e-15);
        expect(maxDiff(eulerMatrix([g, b, a], 'zxy'), R)).toBeLessThan(1e-15);
      }),
      { numRuns: 300 },
    );
  });

  it('mul4 and mat4Point are gl-matrix multiply and transformMat4 (w kept), rowsOf / columnMajor invert', () => {
    property(
      fc.property(arbMat4(), arbMat4(), nonZeroVec3(), (a, b, v) => {
        const want = glm4.multiply([], a, b);
        const got = mul4(a, b);
        for (let i = 0; i < 16; i++) expect(got[i]).toBeCloseTo(want[i], 11);
        const rows4 = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => a[c * 4 + r]));
        expect(columnMajor(rows4)).toEqual(a);
        expect(rowsOf(a)).toEqual(rows4.slice(0, 3).map((row) => row.slice(0, 3)));
        // The same sums in another order: equal values, where a zero may come out as −0 in one
        // and +0 in the other (x + 0 makes both +0).
        const p = mat4Point(a, v).map((x) => x + 0);
        expect(p).toEqual(apply(rows4, [...v, 1]).map((x) => x + 0));
      }),
      { numRuns: 300 },
    );
    expect(columnMajor(affineRows(I3, [1, 2, 3], [4, 5, 6]))).toEqual([
      4, 0, 0, 0, 0, 5, 0, 0, 0, 0, 6, 0, 1, 2, 3, 1,
    ]);
  });
});

describe('quaternions', () => {
  it('the Hamilton product is gl-matrix multiply, and its matrix is the product of the matrices', () => {
    property(
      fc.property(unitQuat(), unitQuat(), (a, b) => {
        const q = hamilton(a, b);
        const want = glq.multiply([], a, b);
        for (let i = 0; i < 4; i++) expect(q[i]).toBeCloseTo(want[i], 14);
        expect(maxDiff(quatMatrix(q), mul(quatMatrix(a), quatMatrix(b)))).toBeLessThan(1e-14);
      }),
      { numRuns: 300 },
    );
  });

  it('axis-angle quaternion, its matrix and Rodrigues agree; axis letters and indices name the axes', () => {
    property(
      fc.property(nonZeroVec3(), angle(), (v, t) => {
        const l = Math.hypot(...v);
        const u = v.map((x) => x / l);
        expect(maxDiff(quatMatrix(axisAngleQuat(u, t)), rodrigues(v, t))).toBeLessThan(1e-14);
        const gq = glq.setAxisAngle([], u, t);
        for (let i = 0; i < 4; i++) expect(axisAngleQuat(u, t)[i]).toBeCloseTo(gq[i], 15);
      }),
      { numRuns: 300 },
    );
    expect(axisAngleQuat('y', 1)).toEqual(axisAngleQuat([0, 1, 0], 1));
    expect(axisAngleQuat(2, 1)).toEqual(axisAngleQuat('Z', 1));
    expect(maxDiff(rodrigues([0, 0, 2], 0.3), Rz(0.3))).toBeLessThan(1e-16);
  });

  it('for all 24 sequences the product of axis quaternions has the matrix of the product of rotations', () => {
    expect(EULER_SEQUENCES).toHaveLength(24);
    expect(new Set(EULER_SEQUENCES).size).toBe(24);
    property(
      fc.property(fc.constantFrom(...EULER_SEQUENCES), angle(), angle(), angle(), (seq, a, b, c) => {
        expect(maxDiff(quatMatrix(eulerQuat([a, b, c], seq)), eulerMatrix([a, b, c], seq))).toBeLessThan(
          1e-14,
        );
        // Extrinsic abc is intrinsic CBA with the angles reversed.
        const flipped = [...seq].reverse().join('').toUpperCase();
        if (seq === seq.toLowerCase())
          expect(maxDiff(eulerMatrix([a, b, c], seq), eulerMatrix([c, b, a], flipped))).toBe(0);
      }),
      { numRuns: 500 },
    );
  });
});
