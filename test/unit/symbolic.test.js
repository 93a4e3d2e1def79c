import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import {
  symbolicEulerMatrix,
  polyToText,
  parsePoly,
  evalPoly,
  matrixToLatex,
} from '../../examples/common/symbolic.js';

// docs/lesson.md#yxz-matrix, typed in as the lesson prints it.
const LESSON_YXZ = [
  ['c1c3 + s1s2s3', 'c3s1s2 - c1s3', 'c2s1'],
  ['c2s3', 'c2c3', '-s2'],
  ['c1s2s3 - s1c3', 's1s3 + c1c3s2', 'c1c2'],
];

// Numeric elementary rotations written here (docs/lesson.md#elementary-rotations), row-major 3x3.
const Rx = (t) => [[1, 0, 0], [0, Math.cos(t), -Math.sin(t)], [0, Math.sin(t), Math.cos(t)]];
const Ry = (t) => [[Math.cos(t), 0, Math.sin(t)], [0, 1, 0], [-Math.sin(t), 0, Math.cos(t)]];
const Rz = (t) => [[Math.cos(t), -Math.sin(t), 0], [Math.sin(t), Math.cos(t), 0], [0, 0, 1]];
const R = { x: Rx, y: Ry, z: Rz };
const mul = (A, B) => A.map((row, r) => B[0].map((_, c) => row.reduce((s, _v, k) => s + A[r][k] * B[k][c], 0)));

const SEQS = ['XYZ', 'YZX', 'ZXY', 'XZY', 'ZYX', 'YXZ', 'ZXZ', 'XYX', 'YZY', 'ZYZ', 'XZX', 'YXY'];
const ALL = [...SEQS, ...SEQS.map((s) => s.toLowerCase())];

describe('symbolic Euler matrices', () => {
  it('YXZ is exactly the lesson matrix', () => {
    const M = symbolicEulerMatrix('YXZ');
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        expect(polyToText(M[r][c])).toBe(polyToText(parsePoly(LESSON_YXZ[r][c])));
      }
    }
  });

  it('the lesson matrix is the extrinsic zxy with the angles reversed', () => {
    const A = symbolicEulerMatrix('YXZ');
    const B = symbolicEulerMatrix('zxy');
    // Renumber B's angles: zxy's angle 1 is the lesson's angle 3 and vice versa.
    const swap = (s) => s.replace(/([cs])([13])/g, (_m, f, i) => `${f}${i === '1' ? 3 : 1}`);
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        expect(polyToText(parsePoly(swap(polyToText(B[r][c]))))).toBe(polyToText(A[r][c]));
      }
    }
  });

  it.each(ALL)('%s evaluates to the product of elementary rotations', (seq) => {
    const M = symbolicEulerMatrix(seq);
    const axes = [...seq.toLowerCase()];
    const intrinsic = seq === seq.toUpperCase();
    property(
      fc.property(fc.tuple(fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true })), (angles) => {
        const [m1, m2, m3] = axes.map((a, i) => R[a](angles[i]));
        const expected = intrinsic ? mul(mul(m1, m2), m3) : mul(mul(m3, m2), m1);
        for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
          expect(Math.abs(evalPoly(M[r][c], angles) - expected[r][c])).toBeLessThan(1e-12);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('renders LaTeX with subscripts', () => {
    const latex = matrixToLatex(symbolicEulerMatrix('YXZ'));
    expect(latex.startsWith('\\begin{bmatrix}')).toBe(true);
    expect(latex).toContain('c_{1}c_{3} + s_{1}s_{2}s_{3}');
    expect(latex).toContain('-s_{2}');
  });

  it('rejects bad sequences', () => {
    for (const bad of ['XXY', 'xyZ', 'abc', 'XY', '']) expect(() => symbolicEulerMatrix(bad)).toThrow(/bad sequence/);
  });
});
