// conventions.js against independent oracles: products of the elementary rotation matrices
// of docs/lesson.md#elementary-rotations written here, the lesson's YXZ closed form (docs/lesson.md#euler-angles), the gimbal identities
// (docs/lesson.md#gimbal-lock), the quaternion matrix (docs/lesson.md#quaternion-matrix), and three.js for the six intrinsic Tait-Bryan orders.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import * as THREE from 'three';
import { quatFromEuler, mat4FromEuler, eulerFromQuat } from '../../src/math/conventions.js';
import {
  ELEMENTARY,
  EULER_SEQUENCES as ALL,
  eulerMatrix,
  maxDiff,
  normalized,
  quatMatrix,
  rowsOf,
  yxzMatrix,
  rotDistDeg,
} from '../oracles.js';

const TAIT_BRYAN_INTRINSIC = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ'];

// The oracles (test/oracles.js): products of elementary rotations for every sequence, the
// quaternion's matrix (of q / |q| here), the upper 3x3 of a column-major Mat4.
const oracleMatrix = eulerMatrix;
const quatMatrixOf = (q) => quatMatrix(normalized(q));
const upper3 = (m) => rowsOf(m);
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
        expect(maxDiff(quatMatrixOf(q), oracleMatrix(a, seq))).toBeLessThan(1e-14);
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
        expect(maxDiff(upper3(m), ELEMENTARY[seq[n]](0.7))).toBeLessThan(1e-15);
      }
    }
  });
});

describe("the lesson's y-x-z sequence (docs/lesson.md#euler-angles)", () => {
  // typed in from the lesson (test/oracles.js), with c1 = cos a, s1 = sin a, c2 = cos b, ...
  const lessonYXZ = yxzMatrix;

  it("'YXZ' with [a, b, g] is the closed form R = Ry(a)·Rx(b)·Rz(g)", () => {
    const m = new Array(16);
    const q = [0, 0, 0, 0];
    property(
      fc.property(angle, angle, angle, (a, b, g) => {
        const R = lessonYXZ(a, b, g);
        expect(maxDiff(upper3(mat4FromEuler(m, [a, b, g], 'YXZ')), R)).toBeLessThan(1e-14);
        expect(maxDiff(quatMatrixOf(quatFromEuler(q, [a, b, g], 'YXZ')), R)).toBeLessThan(1e-14);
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
