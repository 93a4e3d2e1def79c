// Shared by the tests of extreme values (math-*, conventions-extremes, mat3, mat4/*): fast-check generators of extreme finite values and the
// closed forms those tests need (see test/unit/math-copies.test.js for what "defined" means).
import { it } from 'vitest';
import fc from 'fast-check';
import { property } from '../../property.js';
import { glMatrix } from 'gl-matrix';
import { columnMajor, eulerMatrix as productOfElementary, quatMatrix } from '../../oracles.js';
import { EULER_SEQUENCES } from '../../../src/math/index.js';

// gl-matrix as an oracle in float64 (its default storage is Float32Array).
glMatrix.setMatrixArrayType(Array);

export const MIN = Number.MIN_VALUE; // 2^-1074, the smallest subnormal
export const RUNS = { numRuns: 300 };
export const QUICK = { numRuns: 100 };

// ---------------------------------------------------------------- generators

/** A mantissa-like component: zeros of both signs or 2^-20 ≤ |x| ≤ 2, so that 2^e·x stays normal. */
export const digit = fc.oneof(
  {
    weight: 6,
    arbitrary: fc.double({ min: -2, max: 2, noNaN: true }).filter((x) => x === 0 || Math.abs(x) >= 2 ** -20),
  },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, -1, 0.5) },
);
/** Exact power-of-two scale 2^e, e in [-1000, 1000]: scaling by it is exact in float64. */
export const pow2 = fc.integer({ min: -1000, max: 1000 }).map((e) => 2 ** e);
/** ±2^e, e in [-1000, 1000]. */
export const signedPow2 = fc
  .tuple(fc.boolean(), fc.integer({ min: -1000, max: 1000 }))
  .map(([neg, e]) => (neg ? -1 : 1) * 2 ** e);
/** n-vector with at least one component of size ≥ 0.25 (a well-defined direction). */
export const dir = (n) =>
  fc.array(digit, { minLength: n, maxLength: n }).filter((d) => d.some((x) => Math.abs(x) >= 0.25));
/** Integer multiples of MIN_VALUE: exact subnormals whose ratios are exact. */
export const subnormalInts = (n) =>
  fc
    .array(fc.integer({ min: -(2 ** 20), max: 2 ** 20 }), { minLength: n, maxLength: n })
    .filter((k) => k.some((x) => x !== 0));
/**
 * [d, v]: a direction d and the same direction v at any size, d times an exact 2^e or the
 * subnormal k·MIN (then d = k), so that v / |v| is exactly d / |d|.
 */
export const anySize = (n) =>
  fc.oneof(
    dir(n).chain((d) => pow2.map((s) => [d, d.map((c) => c * s)])),
    subnormalInts(n).map((k) => [k, k.map((c) => c * MIN)]),
  );
/** Moderate values for the inner-loop arithmetic: |x| ≤ 1e75, plus the tiny ones and -0. */
export const moderate = fc.oneof(
  { weight: 5, arbitrary: fc.double({ min: -1e75, max: 1e75, noNaN: true }) },
  { weight: 2, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
  {
    weight: 1,
    arbitrary: fc.constantFrom(0, -0, 1e-300, -1e-300, MIN, -MIN, 1e-310, 2.2250738585072014e-308),
  },
);
export const mvec = (n) => fc.array(moderate, { minLength: n, maxLength: n });
/** Any finite double, including the extremes. */
export const anyFinite = fc.oneof(
  fc.double({ noNaN: true, noDefaultInfinity: true }),
  fc.constantFrom(
    0,
    -0,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    MIN,
    -MIN,
    1e-310,
    Number.MAX_VALUE,
    -Number.MAX_VALUE,
  ),
);
/** Angles: ordinary, up to ±1e6 rad, exact multiples of π/2 near 1e6, and a few huge ones. */
export const angle = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: -7, max: 7, noNaN: true }) },
  { weight: 3, arbitrary: fc.double({ min: -1e6, max: 1e6, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(1e6, -1e6, 0, -0, 318309 * Math.PI, 1e-300, MIN) },
);
export const hugeAngle = fc.oneof(angle, fc.double({ min: -1e300, max: 1e300, noNaN: true }));
/** A unit quaternion (normalised in the test, from a well-defined direction). */
export const unitQuat = dir(4).map((d) => {
  const l = Math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2 + d[3] ** 2);
  return d.map((x) => x / l);
});
/** [q, e, t] for T·R(q)·S with scales 2^e (each e in [lo, hi]) and a translation t within ±1e3. */
export const affineScales = (lo, hi) =>
  fc.tuple(
    unitQuat,
    fc.array(fc.integer({ min: lo, max: hi }), { minLength: 3, maxLength: 3 }),
    fc.array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { minLength: 3, maxLength: 3 }),
  );
export const seq = fc.constantFrom(...EULER_SEQUENCES);
export const order = fc.constantFrom('XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX');

/**
 * The two tests of a matrix inverse over affineScales: scales 2^-330 … 2^330 (a normal
 * determinant) to 1e-9 relative, and scales near 2^-345 (a subnormal one) to 1e-5.
 * @param {(tol: number) => (sample: any) => void} closedFormInverse checks one affineScales
 *   sample against the closed-form inverse at relative accuracy `tol`
 */
export function itInvertsAcrossScales(closedFormInverse) {
  it('scales 2^-330 … 2^330 (normal determinant): the closed-form inverse', () => {
    property(fc.property(affineScales(-330, 330), closedFormInverse(1e-9)), RUNS);
  });

  it('scales near 2^-345 (subnormal determinant): still the inverse', () => {
    // det = 2^-1026 … 2^-1056 keeps 18 to 48 bits: relative accuracy 1e-5 at worst.
    property(fc.property(affineScales(-352, -342), closedFormInverse(1e-5)), QUICK);
  });
}

// ---------------------------------------------------------------- closed forms (oracles)

export const hyp = (d) => Math.sqrt(d.reduce((s, x) => s + x * x, 0)); // on mantissas only
export const unit = (d) => d.map((x) => x / hyp(d));
export const allFinite = (a) => Array.from(a).every((x) => Number.isFinite(x));
export const maxAbsDiff = (a, b) => Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

/** Column-major 3x3 of a unit quaternion (docs/lesson.md#quaternion-matrix). */
export const rotOfQuat = (q) => columnMajor(quatMatrix(q));
/** Column-major 3x3 of an Euler sequence, the product of elementary rotations (test/oracles.js). */
export const eulerMatrix = (angles, s) => columnMajor(productOfElementary(angles, s));
/**
 * R(q)·diag(s) as a column-major 4x4 with translation t: column i of the rotation of unit
 * quaternion q (docs/lesson.md#quaternion-matrix) times s[i].
 */
export const rotScale = (q, s, t = [0, 0, 0]) => {
  const R = rotOfQuat(q);
  const column = (i) => [R[3 * i] * s[i], R[3 * i + 1] * s[i], R[3 * i + 2] * s[i], 0];
  return [...column(0), ...column(1), ...column(2), ...t, 1];
};
/** Row i of (R(q)·diag(s))⁻¹ = diag(1/s)·R(q)ᵀ: column i of R(q) divided by s[i]. */
export const inverseRow = (q, s, i) => {
  const R = rotOfQuat(q);
  return [R[3 * i], R[3 * i + 1], R[3 * i + 2]].map((x) => x / s[i]);
};
/** Upper 3x3 of a column-major 4x4. */
export const upper = (m) => [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
/** max |RᵀR - I| for a column-major 3x3. */
export function orthoError(R) {
  let worst = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      let d = 0;
      for (let k = 0; k < 3; k++) d += R[3 * i + k] * R[3 * j + k];
      worst = Math.max(worst, Math.abs(d - (i === j ? 1 : 0)));
    }
  }
  return worst;
}
export const det3 = (m) =>
  m[0] * (m[4] * m[8] - m[5] * m[7]) -
  m[3] * (m[1] * m[8] - m[2] * m[7]) +
  m[6] * (m[1] * m[5] - m[2] * m[4]);
/** Canonical ranges of eulerFromQuat/eulerFromMat4 for sequence s. */
export function inCanonicalRange(a, s) {
  const proper = s[0].toUpperCase() === s[2].toUpperCase();
  const [lo, hi] = proper ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
  return (
    Math.abs(a[0]) <= Math.PI + 1e-15 &&
    Math.abs(a[2]) <= Math.PI + 1e-15 &&
    a[1] >= lo - 1e-15 &&
    a[1] <= hi + 1e-15
  );
}
