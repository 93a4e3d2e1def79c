import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { rotationAxes, singularValues3, degreesOfFreedom, LOCK_SIGMA } from '../../examples/gimbal-lock/jacobian.js';

// Oracles written here: elementary rotations of docs/lesson.md#elementary-rotations (row-major 3x3) and their products.
const Rx = (t) => [[1, 0, 0], [0, Math.cos(t), -Math.sin(t)], [0, Math.sin(t), Math.cos(t)]];
const Ry = (t) => [[Math.cos(t), 0, Math.sin(t)], [0, 1, 0], [-Math.sin(t), 0, Math.cos(t)]];
const Rz = (t) => [[Math.cos(t), -Math.sin(t), 0], [Math.sin(t), Math.cos(t), 0], [0, 0, 1]];
const R = { x: Rx, y: Ry, z: Rz };
const mul = (A, B) => A.map((_, r) => [0, 1, 2].map((c) => A[r][0] * B[0][c] + A[r][1] * B[1][c] + A[r][2] * B[2][c]));
const transpose = (A) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => A[c][r]));

/** R(angles) for a sequence: intrinsic 'ABC' = R_A R_B R_C; extrinsic 'abc' = R_c R_b R_a. */
function euler(seq, angles) {
  const f = [0, 1, 2].map((i) => R[seq[i].toLowerCase()](angles[i]));
  return seq === seq.toUpperCase() ? mul(mul(f[0], f[1]), f[2]) : mul(mul(f[2], f[1]), f[0]);
}

/** ωi by central finite differences: dR/dθi · Rᵀ = [ωi]×, read off the skew matrix. */
function omegaFD(seq, angles, i, h = 1e-6) {
  const plus = angles.slice();
  const minus = angles.slice();
  plus[i] += h;
  minus[i] -= h;
  const A = euler(seq, plus);
  const B = euler(seq, minus);
  const dR = A.map((row, r) => row.map((v, c) => (v - B[r][c]) / (2 * h)));
  const W = mul(dR, transpose(euler(seq, angles)));
  return [W[2][1], W[0][2], W[1][0]];
}

const TAIT_BRYAN = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ'];
const PROPER = ['ZXZ', 'XYX', 'YZY', 'ZYZ', 'XZX', 'YXY'];
const ALL = [...TAIT_BRYAN, ...PROPER, ...TAIT_BRYAN.map((s) => s.toLowerCase()), ...PROPER.map((s) => s.toLowerCase())];
const DEG = Math.PI / 180;
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

describe('rotationAxes', () => {
  it('equals the angular velocities of the Euler map (finite differences), all 24 sequences', () => {
    property(
      fc.property(fc.constantFrom(...ALL), angle, angle, angle, (seq, a, b, c) => {
        const out = rotationAxes(new Array(9), seq, [a, b, c]);
        for (let i = 0; i < 3; i++) {
          const w = omegaFD(seq, [a, b, c], i);
          for (let k = 0; k < 3; k++) expect(out[i * 3 + k]).toBeCloseTo(w[k], 7);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('YXZ at the lesson angles: ω0 = y, ω1 = Ry(α)x, ω2 = Ry(α)Rx(β)z', () => {
    const [a, b, g] = [0.3, -1.1, 2.0];
    const out = rotationAxes(new Float64Array(9), 'YXZ', [a, b, g]);
    const x1 = mul(Ry(a), [[1], [0], [0]]).map((r) => r[0]);
    const z2 = mul(mul(Ry(a), Rx(b)), [[0], [0], [1]]).map((r) => r[0]);
    expect(Array.from(out.slice(0, 3))).toEqual([0, 1, 0]);
    out.slice(3, 6).forEach((v, k) => expect(v).toBeCloseTo(x1[k], 14));
    out.slice(6, 9).forEach((v, k) => expect(v).toBeCloseTo(z2[k], 14));
  });

  it('returns out and rejects bad sequences with a message naming the file', () => {
    const out = new Array(9);
    expect(rotationAxes(out, 'YXZ', [0, 0, 0])).toBe(out);
    expect(() => rotationAxes(out, 'YYZ', [0, 0, 0])).toThrow(/jacobian\.js.*"YYZ"/);
    expect(() => rotationAxes(out, 'yXz', [0, 0, 0])).toThrow(RangeError);
  });
});

describe('singularValues3', () => {
  it('recovers |d| of U·diag(d)·V for rotations U, V (built here)', () => {
    property(
      fc.property(
        angle,
        angle,
        angle,
        angle,
        fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 3, maxLength: 3 }),
        (a, b, c, e, d) => {
          const U = mul(Rx(a), Ry(b));
          const V = mul(Rz(c), Rx(e));
          const D = [[d[0], 0, 0], [0, d[1], 0], [0, 0, d[2]]];
          const M = mul(mul(U, D), V);
          const colMajor = [0, 1, 2].flatMap((col) => [M[0][col], M[1][col], M[2][col]]);
          const s = singularValues3(colMajor);
          const want = d.map(Math.abs).sort((p, q) => q - p);
          // σ² is what Jacobi finds, so a tiny σ has absolute error ~ sqrt(1e-16 · σ1²)
          s.forEach((v, k) => expect(Math.abs(v - want[k])).toBeLessThan(1e-7));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('handles diagonal, zero and rank-1 matrices', () => {
    expect(singularValues3([2, 0, 0, 0, -5, 0, 0, 0, 1])).toEqual([5, 2, 1]);
    expect(singularValues3([0, 0, 0, 0, 0, 0, 0, 0, 0])).toEqual([0, 0, 0]);
    const s = singularValues3([1, 2, 2, 2, 4, 4, 0, 0, 0]); // columns (1,2,2), 2·(1,2,2), 0
    expect(s[0]).toBeCloseTo(Math.sqrt(5) * 3, 12);
    expect(s[1]).toBeLessThan(1e-7);
    expect(s[2]).toBeLessThan(1e-7);
  });
});

describe('degreesOfFreedom', () => {
  it('Tait-Bryan: the smallest singular value is sqrt(1 - |sin θ1|) (closed form)', () => {
    property(
      fc.property(fc.constantFrom(...TAIT_BRYAN), angle, angle, angle, (seq, a, b, c) => {
        const { sigma } = degreesOfFreedom(seq, [a, b, c]);
        expect(Math.abs(sigma[2] - Math.sqrt(1 - Math.abs(Math.sin(b))))).toBeLessThan(1e-7);
        expect(sigma[1]).toBeCloseTo(1, 9);
        expect(sigma[0]).toBeCloseTo(Math.sqrt(1 + Math.abs(Math.sin(b))), 9);
      }),
      { numRuns: 300 },
    );
  });

  it('Tait-Bryan: dof is 2 exactly within 1° of ±90° of the middle angle, 3 elsewhere', () => {
    for (const seq of TAIT_BRYAN) {
      for (let tenth = -1800; tenth <= 1800; tenth++) {
        const deg = tenth / 10;
        const nearLock = Math.abs(Math.abs(deg) - 90) <= 1 + 1e-9;
        const { dof } = degreesOfFreedom(seq, [0.7, deg * DEG, -1.3]);
        if (dof !== (nearLock ? 2 : 3)) throw new Error(`${seq} β=${deg}°: dof ${dof}`);
      }
      // just inside / just outside the band
      expect(degreesOfFreedom(seq, [0, 89 * DEG, 0]).dof).toBe(2);
      expect(degreesOfFreedom(seq, [0, -91 * DEG, 0]).dof).toBe(2);
      expect(degreesOfFreedom(seq, [0, 88.99 * DEG, 0]).dof).toBe(3);
      expect(degreesOfFreedom(seq, [0, 45 * DEG, 0]).dof).toBe(3);
    }
  });

  it('at the lock the first and third axes coincide (up to sign) and the middle is perpendicular', () => {
    for (const seq of TAIT_BRYAN) {
      for (const b of [90, -90]) {
        const { dof, axes } = degreesOfFreedom(seq, [0.4, b * DEG, 1.9]);
        expect(dof).toBe(2);
        const dot02 = axes[0] * axes[6] + axes[1] * axes[7] + axes[2] * axes[8];
        const dot01 = axes[0] * axes[3] + axes[1] * axes[4] + axes[2] * axes[5];
        expect(Math.abs(dot02)).toBeCloseTo(1, 12);
        expect(dot01).toBeCloseTo(0, 12);
      }
    }
  });

  it('proper Euler angles lock at θ1 = 0 and 180°: sqrt(1 - |cos θ1|)', () => {
    for (const seq of [...PROPER, ...PROPER.map((s) => s.toLowerCase())]) {
      expect(degreesOfFreedom(seq, [0.2, 0, 0.5]).dof).toBe(2);
      expect(degreesOfFreedom(seq, [0.2, Math.PI, 0.5]).dof).toBe(2);
      expect(degreesOfFreedom(seq, [0.2, Math.PI / 2, 0.5]).dof).toBe(3);
      const b = 0.8;
      expect(degreesOfFreedom(seq, [1, b, 2]).sigma[2]).toBeCloseTo(Math.sqrt(1 - Math.abs(Math.cos(b))), 9);
    }
  });

  it('LOCK_SIGMA is the smallest singular value 1° from the lock', () => {
    expect(LOCK_SIGMA).toBeCloseTo(Math.sqrt(2) * Math.sin(0.5 * DEG), 7);
  });
});
