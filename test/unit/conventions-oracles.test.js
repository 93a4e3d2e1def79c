// conventions.js against independent oracles: products of the elementary rotation matrices
// of docs/lesson.md#elementary-rotations written here, the lesson's YXZ closed form (#yxz-matrix), the gimbal identities
// (#gimbal-lock), the quaternion matrix (#quaternion-matrix), and three.js for the six intrinsic Tait-Bryan orders.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import * as THREE from 'three';
import { quatFromEuler, mat4FromEuler, eulerFromQuat } from '../../src/math/conventions.js';

const ALL = [
  'XYZ',
  'YZX',
  'ZXY',
  'XZY',
  'ZYX',
  'YXZ',
  'ZXZ',
  'XYX',
  'YZY',
  'ZYZ',
  'XZX',
  'YXY',
  'xyz',
  'yzx',
  'zxy',
  'xzy',
  'zyx',
  'yxz',
  'zxz',
  'xyx',
  'yzy',
  'zyz',
  'xzx',
  'yxy',
];
const TAIT_BRYAN_INTRINSIC = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ'];

// --- the oracle: docs/lesson.md#elementary-rotations, row-major 3x3 arrays -------------------------------------
const Rx = (b) => [
  [1, 0, 0],
  [0, Math.cos(b), -Math.sin(b)],
  [0, Math.sin(b), Math.cos(b)],
];
const Ry = (a) => [
  [Math.cos(a), 0, Math.sin(a)],
  [0, 1, 0],
  [-Math.sin(a), 0, Math.cos(a)],
];
const Rz = (g) => [
  [Math.cos(g), -Math.sin(g), 0],
  [Math.sin(g), Math.cos(g), 0],
  [0, 0, 1],
];
const ELEMENTARY = { x: Rx, y: Ry, z: Rz };
function mul3(A, B) {
  const C = [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++) C[r][c] = A[r][0] * B[0][c] + A[r][1] * B[1][c] + A[r][2] * B[2][c];
  return C;
}
/** intrinsic (uppercase) R1·R2·R3, extrinsic (lowercase) R3·R2·R1 */
function oracleMatrix(angles, seq) {
  const R = [0, 1, 2].map((n) => ELEMENTARY[seq[n].toLowerCase()](angles[n]));
  return seq === seq.toUpperCase() ? mul3(mul3(R[0], R[1]), R[2]) : mul3(mul3(R[2], R[1]), R[0]);
}
/** docs/lesson.md#quaternion-matrix, after normalising q */
function quatMatrix(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  const [x, y, z, w] = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  return [
    [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w],
    [2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w],
    [2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y],
  ];
}
const upper3 = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[4 * c + r]));
function maxDiff(A, B) {
  let d = 0;
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(A[r][c] - B[r][c]));
  return d;
}
/** rotation angle of p⁻¹q in degrees, 2·atan2(|vec|, |w|): stable for tiny angles, sign-free */
function rotDistDeg(p, q) {
  const w = p[3] * q[3] + p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const x = p[3] * q[0] - q[3] * p[0] - (p[1] * q[2] - p[2] * q[1]);
  const y = p[3] * q[1] - q[3] * p[1] - (p[2] * q[0] - p[0] * q[2]);
  const z = p[3] * q[2] - q[3] * p[2] - (p[0] * q[1] - p[1] * q[0]);
  return (2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w)) * 180) / Math.PI;
}
const angDiff = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

const angle = fc.double({ min: -4 * Math.PI, max: 4 * Math.PI, noNaN: true });
const angles3 = fc.tuple(angle, angle, angle);
const seqArb = fc.constantFrom(...ALL);

describe('elementary-rotation products (docs/lesson.md#elementary-rotations), all 24 sequences', () => {
  it('mat4FromEuler equals R1·R2·R3 (intrinsic) / R3·R2·R1 (extrinsic), column-major, no translation', () => {
    const m = new Array(16);
    property(
      fc.property(seqArb, angles3, (seq, a) => {
        mat4FromEuler(m, a, seq);
        expect(maxDiff(upper3(m), oracleMatrix(a, seq))).toBeLessThan(1e-14);
        expect([m[3], m[7], m[11], m[12], m[13], m[14], m[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
      }),
      { numRuns: 12000 },
    );
  });

  it('the matrix of quatFromEuler (docs/lesson.md#quaternion-matrix) equals the same product, and q is unit', () => {
    const q = [0, 0, 0, 0];
    property(
      fc.property(seqArb, angles3, (seq, a) => {
        quatFromEuler(q, a, seq);
        expect(Math.abs(Math.hypot(...q) - 1)).toBeLessThan(1e-15);
        expect(maxDiff(quatMatrix(q), oracleMatrix(a, seq))).toBeLessThan(1e-14);
      }),
      { numRuns: 12000 },
    );
  });

  it('each sequence really uses its letters: a single non-zero angle is the elementary rotation', () => {
    const m = new Array(16);
    for (const seq of ALL) {
      for (let n = 0; n < 3; n++) {
        const a = [0, 0, 0];
        a[n] = 0.7;
        mat4FromEuler(m, a, seq);
        expect(maxDiff(upper3(m), ELEMENTARY[seq[n].toLowerCase()](0.7))).toBeLessThan(1e-15);
      }
    }
  });
});

describe("the lesson's y-x-z sequence (docs/lesson.md#yxz-matrix)", () => {
  // typed in from the lesson, with c1 = cos a, s1 = sin a, c2 = cos b, ...
  function lessonYXZ(a, b, g) {
    const [c1, s1, c2, s2, c3, s3] = [
      Math.cos(a),
      Math.sin(a),
      Math.cos(b),
      Math.sin(b),
      Math.cos(g),
      Math.sin(g),
    ];
    return [
      [c1 * c3 + s1 * s2 * s3, c3 * s1 * s2 - c1 * s3, c2 * s1],
      [c2 * s3, c2 * c3, -s2],
      [c1 * s2 * s3 - s1 * c3, s1 * s3 + c1 * c3 * s2, c1 * c2],
    ];
  }

  it("'YXZ' with [a, b, g] is the closed form R = Ry(a)·Rx(b)·Rz(g)", () => {
    const m = new Array(16);
    const q = [0, 0, 0, 0];
    property(
      fc.property(angle, angle, angle, (a, b, g) => {
        const R = lessonYXZ(a, b, g);
        expect(maxDiff(upper3(mat4FromEuler(m, [a, b, g], 'YXZ')), R)).toBeLessThan(1e-14);
        expect(maxDiff(quatMatrix(quatFromEuler(q, [a, b, g], 'YXZ')), R)).toBeLessThan(1e-14);
      }),
      { numRuns: 6000 },
    );
  });

  it("intrinsic 'YXZ' [a, b, g] equals extrinsic 'zxy' [g, b, a]", () => {
    const q1 = [0, 0, 0, 0];
    const q2 = [0, 0, 0, 0];
    const m1 = new Array(16);
    const m2 = new Array(16);
    property(
      fc.property(angle, angle, angle, (a, b, g) => {
        quatFromEuler(q1, [a, b, g], 'YXZ');
        quatFromEuler(q2, [g, b, a], 'zxy');
        for (let n = 0; n < 4; n++) expect(Math.abs(q1[n] - q2[n])).toBeLessThan(1e-15);
        mat4FromEuler(m1, [a, b, g], 'YXZ');
        mat4FromEuler(m2, [g, b, a], 'zxy');
        for (let n = 0; n < 16; n++) expect(Math.abs(m1[n] - m2[n])).toBeLessThan(1e-15);
      }),
      { numRuns: 6000 },
    );
  });

  it('matches the lesson at a hand-picked point (30°, 45°, 60°)', () => {
    const d = Math.PI / 180;
    const m = mat4FromEuler(new Array(16), [30 * d, 45 * d, 60 * d], 'YXZ');
    // R[1][2] = -sin b, R[1][1] = cos b cos g, R[0][2] = cos b sin a
    expect(m[9]).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(m[5]).toBeCloseTo(Math.SQRT1_2 * 0.5, 15);
    expect(m[8]).toBeCloseTo(Math.SQRT1_2 * 0.5, 15);
  });
});

describe('gimbal lock identities (docs/lesson.md#gimbal-lock)', () => {
  const q1 = [0, 0, 0, 0];
  const q2 = [0, 0, 0, 0];
  const out = [0, 0, 0];

  it('b = +90°: R(a + d, 90°, g + d) = R(a, 90°, g); b = -90°: R(a + d, -90°, g - d) = R(a, -90°, g)', () => {
    const m1 = new Array(16);
    const m2 = new Array(16);
    property(
      fc.property(angle, angle, angle, fc.boolean(), (a, g, d, up) => {
        const b = up ? Math.PI / 2 : -Math.PI / 2;
        const moved = [a + d, b, up ? g + d : g - d];
        expect(rotDistDeg(quatFromEuler(q1, moved, 'YXZ'), quatFromEuler(q2, [a, b, g], 'YXZ'))).toBeLessThan(
          1e-11,
        );
        expect(
          maxDiff(upper3(mat4FromEuler(m1, moved, 'YXZ')), upper3(mat4FromEuler(m2, [a, b, g], 'YXZ'))),
        ).toBeLessThan(1e-13);
        // and the oracle itself obeys it, so the identity is the lesson's, not ours
        expect(maxDiff(oracleMatrix(moved, 'YXZ'), oracleMatrix([a, b, g], 'YXZ'))).toBeLessThan(1e-13);
      }),
      { numRuns: 6000 },
    );
  });

  it('eulerFromQuat at the lock gives third = 0 and first = a - g (b = +90°) or a + g (b = -90°)', () => {
    property(
      fc.property(angle, angle, fc.boolean(), (a, g, up) => {
        const b = up ? Math.PI / 2 : -Math.PI / 2;
        eulerFromQuat(out, quatFromEuler(q1, [a, b, g], 'YXZ'), 'YXZ');
        expect(out[2]).toBe(0);
        expect(Math.abs(out[1] - b)).toBeLessThan(1e-15);
        expect(angDiff(out[0], up ? a - g : a + g)).toBeLessThan(1e-13);
      }),
      { numRuns: 6000 },
    );
  });
});

describe('three.js as oracle for the 6 intrinsic Tait-Bryan orders', () => {
  const tq = new THREE.Quaternion();
  const te = new THREE.Euler();
  const q = [0, 0, 0, 0];
  const out = [0, 0, 0];
  const byAxis = (e, seq) => [0, 1, 2].map((n) => e[seq[n].toLowerCase()]);

  it('THREE.Euler(x, y, z, order) → Quaternion equals quatFromEuler with the angles in letter order', () => {
    property(
      fc.property(fc.constantFrom(...TAIT_BRYAN_INTRINSIC), angles3, (order, [x, y, z]) => {
        tq.setFromEuler(te.set(x, y, z, order));
        quatFromEuler(q, byAxis({ x, y, z }, order), order);
        // both are the plain product of half-angle quaternions, so even the sign agrees
        expect(Math.abs(q[0] - tq.x)).toBeLessThan(1e-15);
        expect(Math.abs(q[1] - tq.y)).toBeLessThan(1e-15);
        expect(Math.abs(q[2] - tq.z)).toBeLessThan(1e-15);
        expect(Math.abs(q[3] - tq.w)).toBeLessThan(1e-15);
      }),
      { numRuns: 12000 },
    );
  });

  it('away from the lock, eulerFromQuat gives the angles of THREE.Euler.setFromQuaternion', () => {
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    property(
      fc.property(fc.constantFrom(...TAIT_BRYAN_INTRINSIC), unit, unit, unit, unit, (order, a, b, c, d) => {
        const n = Math.hypot(a, b, c, d);
        fc.pre(n > 1e-3);
        tq.set(a / n, b / n, c / n, d / n);
        te.setFromQuaternion(tq, order);
        eulerFromQuat(out, [a, b, c, d], order);
        const three = byAxis(te, order);
        fc.pre(Math.abs(Math.cos(three[1])) > 1e-2); // three.js uses asin: trust it only here
        expect(Math.abs(out[1] - three[1])).toBeLessThan(1e-11);
        expect(angDiff(out[0], three[0])).toBeLessThan(1e-11);
        expect(angDiff(out[2], three[2])).toBeLessThan(1e-11);
      }),
      { numRuns: 8000 },
    );
  });
});
