// Round trips through conventions.js for all 24 sequences: quaternion → angles → quaternion,
// angles → quaternion → angles (canonical form), and the matrix paths, over uniform random
// rotations and at/near the gimbal-lock singularity. Start rotations come from oracles written
// here (a product of axis-angle quaternions, a product of docs/lesson.md#elementary-rotations matrices), so the code
// under test is never its own reference. The worst errors are printed per family.
import { describe, it, expect, afterAll } from 'vitest';
import fc from 'fast-check';
import { property } from '../property.js';
import { quatFromEuler, eulerFromQuat, mat4FromEuler, eulerFromMat4 } from '../../src/math/conventions.js';
import {
  EULER_SEQUENCES as ALL,
  affineRows,
  columnMajor,
  eulerMatrix,
  eulerQuat,
  isIntrinsic,
  mul,
  normalized,
  quatMatrix,
  rotDistDeg,
} from '../oracles.js';

const isProper = (seq) => seq[0].toLowerCase() === seq[2].toLowerCase();
const family = (seq) =>
  `${isIntrinsic(seq) ? 'intrinsic' : 'extrinsic'} ${isProper(seq) ? 'proper' : 'Tait-Bryan'}`;
const GOAL_DEG = 1e-6;

// --- oracles (test/oracles.js): intrinsic q1 ⊗ q2 ⊗ q3, extrinsic q3 ⊗ q2 ⊗ q1 of axis-angle
// quaternions, and the same products of elementary rotation matrices ---
const oracleQuat = eulerQuat;
const oracleMatrix = eulerMatrix;
/** The quaternion's matrix of q / |q| as a column-major 4x4, with a junk translation that must be ignored. */
const quatToMat4 = (q) => columnMajor(affineRows(quatMatrix(normalized(q)), [5, -7, 3]));
/** rotation angle between two 3x3 rotations, degrees: from |R1ᵀR2 - (R1ᵀR2)ᵀ| and the trace */
function matDistDeg(A, B) {
  const C = mul(
    [0, 1, 2].map((r) => [0, 1, 2].map((c) => A[c][r])),
    B,
  );
  const s = Math.hypot(C[2][1] - C[1][2], C[0][2] - C[2][0], C[1][0] - C[0][1]) / 2;
  const c = (C[0][0] + C[1][1] + C[2][2] - 1) / 2;
  return (Math.atan2(s, c) * 180) / Math.PI;
}
const angDiff = (a, b) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

function expectCanonical(e, seq) {
  for (const v of e) expect(Number.isFinite(v)).toBe(true);
  expect(Math.abs(e[0])).toBeLessThanOrEqual(Math.PI);
  expect(Math.abs(e[2])).toBeLessThanOrEqual(Math.PI);
  if (isProper(seq)) {
    expect(e[1]).toBeGreaterThanOrEqual(0);
    expect(e[1]).toBeLessThanOrEqual(Math.PI);
  } else {
    expect(Math.abs(e[1])).toBeLessThanOrEqual(Math.PI / 2);
  }
}

// worst errors, printed at the end: worst[case][family] in degrees
const worst = {};
function record(kase, seq, deg) {
  const row = (worst[kase] ??= {});
  row[family(seq)] = Math.max(row[family(seq)] ?? 0, deg);
}
afterAll(() => {
  console.log('worst round-trip error (degrees):');
  console.table(worst);
});

// --- arbitraries -------------------------------------------------------------------------
const seqArb = fc.constantFrom(...ALL);
const unit01 = fc.double({ min: 0, max: 1, noNaN: true });
/** Shoemake's uniform random rotation from three uniforms */
const uniformQuat = fc.tuple(unit01, unit01, unit01).map(([u1, u2, u3]) => {
  const a = Math.sqrt(1 - u1);
  const b = Math.sqrt(u1);
  return [
    a * Math.sin(2 * Math.PI * u2),
    a * Math.cos(2 * Math.PI * u2),
    b * Math.sin(2 * Math.PI * u3),
    b * Math.cos(2 * Math.PI * u3),
  ];
});
const turn = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** singular value of the middle angle, plus ±10^-k (k = 2..9) or exactly 0 */
const nearSingular = (seq) =>
  fc
    .tuple(fc.boolean(), fc.integer({ min: 1, max: 9 }), fc.boolean(), turn, turn)
    .map(([hi, k, neg, a, c]) => {
      const sing = isProper(seq) ? (hi ? Math.PI : 0) : hi ? Math.PI / 2 : -Math.PI / 2;
      const off = k === 1 ? 0 : (neg ? -1 : 1) * 10 ** -k;
      return { angles: [a, sing + off, c], k: k === 1 ? 'exact' : k };
    });
const seqNear = seqArb.chain((seq) => nearSingular(seq).map((s) => ({ seq, ...s })));
const scale = fc.double({ min: 1e-3, max: 1e3, noNaN: true });

describe('quaternion → Euler → quaternion, all 24 sequences', () => {
  const e = [0, 0, 0];
  const q2 = [0, 0, 0, 0];

  it(`uniform random rotations come back within ${GOAL_DEG}° and the angles are canonical`, () => {
    property(
      fc.property(seqArb, uniformQuat, scale, fc.boolean(), (seq, q, s, flip) => {
        const input = q.map((v) => (flip ? -s : s) * v); // any scale, either sign
        eulerFromQuat(e, input, seq);
        expectCanonical(e, seq);
        quatFromEuler(q2, e, seq);
        const d = rotDistDeg(q, q2);
        record('uniform random', seq, d);
        expect(d).toBeLessThan(GOAL_DEG);
      }),
      { numRuns: 15000 },
    );
  });

  it(`near the singularity (±1e-2 … ±1e-9 rad) and exactly at it: back within ${GOAL_DEG}°`, () => {
    property(
      fc.property(seqNear, scale, ({ seq, angles, k }, s) => {
        const q = oracleQuat(angles, seq).map((v) => v * s);
        eulerFromQuat(e, q, seq);
        expectCanonical(e, seq);
        // the middle angle itself is accurate right at the singularity (atan2, not acos/asin):
        // the canonical one is the singular value moved by |offset| into the range
        const sing = Math.round(angles[1] / (Math.PI / 2)) * (Math.PI / 2); // 0, ±π/2 or π
        const off = Math.abs(angles[1] - sing);
        const expected = sing > 0 ? sing - off : sing + off;
        expect(Math.abs(e[1] - expected)).toBeLessThan(1e-13);
        quatFromEuler(q2, e, seq);
        const d = rotDistDeg(q, q2);
        record(k === 'exact' ? 'at singularity' : 'near singularity', seq, d);
        expect(d).toBeLessThan(GOAL_DEG);
      }),
      { numRuns: 15000 },
    );
  });

  it('deterministic sweep: every sequence, both singular values, offsets ±10^-k, k = 2..12, and 0', () => {
    for (const seq of ALL) {
      const sings = isProper(seq) ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
      for (const sing of sings) {
        for (let k = 2; k <= 13; k++) {
          for (const sign of [1, -1]) {
            const off = k === 13 ? 0 : sign * 10 ** -k;
            for (let n = 0; n < 16; n++) {
              const angles = [-3 + 0.4 * n, sing + off, 2.9 - 0.37 * n];
              const q = oracleQuat(angles, seq);
              const d = rotDistDeg(q, quatFromEuler(q2, eulerFromQuat(e, q, seq), seq));
              record(k === 13 ? 'at singularity' : 'near singularity', seq, d);
              expect(d).toBeLessThan(GOAL_DEG);
            }
          }
        }
      }
    }
  });

  it('exactly at the singularity the third angle is 0 and the first carries the whole turn', () => {
    property(
      fc.property(seqArb, fc.boolean(), turn, turn, (seq, hi, a, c) => {
        const sing = isProper(seq) ? (hi ? Math.PI : 0) : hi ? Math.PI / 2 : -Math.PI / 2;
        const q = oracleQuat([a, sing, c], seq);
        eulerFromQuat(e, q, seq);
        expect(e[2]).toBe(0);
        expect(Object.is(e[2], -0)).toBe(false);
        expect(Math.abs(e[1] - sing)).toBeLessThan(1e-14);
        // the same rotation with the third angle 0
        expect(rotDistDeg(q, oracleQuat([e[0], sing, 0], seq))).toBeLessThan(1e-11);
      }),
      { numRuns: 8000 },
    );
  });

  it('well away from the singularity the third angle is not forced to 0', () => {
    const q = oracleQuat([0.3, 1e-6, 0.5], 'ZXZ');
    eulerFromQuat(e, q, 'ZXZ');
    expect(e[0]).toBeCloseTo(0.3, 9);
    expect(e[2]).toBeCloseTo(0.5, 9);
  });
});

describe('Euler → quaternion → Euler returns the canonical form', () => {
  const q = [0, 0, 0, 0];
  const e = [0, 0, 0];
  const margin = 1e-3;
  const inner = fc.double({ min: -Math.PI + margin, max: Math.PI - margin, noNaN: true });
  const tb = fc.double({ min: -Math.PI / 2 + margin, max: Math.PI / 2 - margin, noNaN: true });
  const pr = fc.double({ min: margin, max: Math.PI - margin, noNaN: true });

  it('angles already canonical and non-singular come back unchanged (the canonical form is unique there)', () => {
    property(
      fc.property(seqArb, inner, tb, pr, inner, (seq, a, bt, bp, c) => {
        const angles = [a, isProper(seq) ? bp : bt, c];
        eulerFromQuat(e, quatFromEuler(q, angles, seq), seq);
        expect(Math.abs(e[0] - angles[0])).toBeLessThan(1e-9);
        expect(Math.abs(e[1] - angles[1])).toBeLessThan(1e-12);
        expect(Math.abs(e[2] - angles[2])).toBeLessThan(1e-9);
      }),
      { numRuns: 12000 },
    );
  });

  it('any angles (±20 rad) come back canonical and as the same rotation as the oracle product', () => {
    const wide = fc.double({ min: -20, max: 20, noNaN: true });
    property(
      fc.property(seqArb, wide, wide, wide, (seq, a, b, c) => {
        eulerFromQuat(e, quatFromEuler(q, [a, b, c], seq), seq);
        expectCanonical(e, seq);
        expect(rotDistDeg(oracleQuat([a, b, c], seq), oracleQuat(e, seq))).toBeLessThan(GOAL_DEG);
      }),
      { numRuns: 8000 },
    );
  });

  it('known canonicalisations: Tait-Bryan (a, π - b, c) ≡ (a + π, b, c + π); proper (a, -b, c) ≡ (a + π, b, c + π)', () => {
    property(
      fc.property(seqArb, inner, tb, pr, inner, (seq, a, bt, bp, c) => {
        const b = isProper(seq) ? bp : bt;
        const other = [a + Math.PI, isProper(seq) ? -b : Math.PI - b, c + Math.PI];
        eulerFromQuat(e, quatFromEuler(q, other, seq), seq);
        expect(angDiff(e[0], a)).toBeLessThan(1e-9);
        expect(Math.abs(e[1] - b)).toBeLessThan(1e-12);
        expect(angDiff(e[2], c)).toBeLessThan(1e-9);
      }),
      { numRuns: 4000 },
    );
  });
});

describe('matrix paths', () => {
  const m = new Array(16);
  const e = [0, 0, 0];
  const q2 = [0, 0, 0, 0];

  it('oracle matrix (scaled columns, junk translation) → eulerFromMat4 → same rotation, uniform and near-singular', () => {
    const caseArb = fc.oneof(
      fc.tuple(seqArb, turn, turn, turn).map(([seq, a, b, c]) => ({ seq, angles: [a, b, c] })),
      seqNear,
    );
    property(
      fc.property(caseArb, scale, scale, scale, ({ seq, angles }, s0, s1, s2) => {
        const R = oracleMatrix(angles, seq);
        const s = [s0, s1, s2];
        const M = [0, 1, 2, 3].flatMap((c) =>
          c === 3 ? [1, 2, 3, 1] : [R[0][c] * s[c], R[1][c] * s[c], R[2][c] * s[c], 0],
        );
        eulerFromMat4(e, M, seq);
        expectCanonical(e, seq);
        const d = matDistDeg(R, oracleMatrix(e, seq));
        record('matrix → Euler → matrix', seq, d);
        expect(d).toBeLessThan(GOAL_DEG);
      }),
      { numRuns: 12000 },
    );
  });

  it('near-singular rotations through the matrix path come back within the goal', () => {
    property(
      fc.property(seqNear, ({ seq, angles }) => {
        const q = oracleQuat(angles, seq);
        eulerFromMat4(e, quatToMat4(q), seq);
        expectCanonical(e, seq);
        const d = rotDistDeg(q, quatFromEuler(q2, e, seq));
        record('matrix → Euler → matrix', seq, d);
        expect(d).toBeLessThan(GOAL_DEG);
      }),
      { numRuns: 10000 },
    );
  });

  it('mat4FromEuler → eulerFromMat4 agrees with quatFromEuler → eulerFromQuat', () => {
    const e2 = [0, 0, 0];
    property(
      fc.property(seqArb, turn, turn, turn, (seq, a, b, c) => {
        eulerFromMat4(e, mat4FromEuler(m, [a, b, c], seq), seq);
        eulerFromQuat(e2, quatFromEuler(q2, [a, b, c], seq), seq);
        // same rotation; the angles agree except where they are ill-conditioned
        expect(rotDistDeg(oracleQuat(e, seq), oracleQuat(e2, seq))).toBeLessThan(1e-9);
      }),
      { numRuns: 6000 },
    );
  });
});
