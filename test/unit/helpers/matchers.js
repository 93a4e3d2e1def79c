// Shared tolerance helpers for the math tests.
//
// Importing this file registers two vitest matchers:
//   expect(actual).toBeCloseToArray(expected, tol = 1e-12)   element-wise |a - e| <= tol·max(1, |e|)
//   expect(q).toEqualRotation(r, tol = 1e-12)                quaternions equal up to sign (q ~ -q)
// and exports the plain functions behind them for use in fast-check properties, plus shared
// fast-check arbitraries. The closed forms the tests compare against are in test/oracles.js.
import { expect } from 'vitest';
import fc from 'fast-check';

/**
 * Largest element-wise difference, relative to max(1, |expected|). Infinity on a length
 * mismatch or when a value is NaN.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number}
 */
export function maxRelDiff(a, b) {
  if (a.length !== b.length) return Infinity;
  let worst = 0;
  for (let i = 0; i < a.length; i++) {
    if (a[i] === b[i]) continue; // also equal infinities
    const d = Math.abs(a[i] - b[i]) / Math.max(1, Math.abs(b[i]));
    if (Number.isNaN(d)) return Infinity;
    if (d > worst) worst = d;
  }
  return worst;
}

/**
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @param {number} [tol=1e-12]
 * @returns {boolean} every element within tol (relative to max(1, |b[i]|))
 */
export function closeTo(a, b, tol = 1e-12) {
  return maxRelDiff(a, b) <= tol;
}

/**
 * The aliasings of an operation out.op(a, b) (gl-matrix style) beyond a separate out:
 * this.op(b) with this = a, a.op(a, b) (out is a) and b.op(a, b) (out is b). Each result
 * must equal `want` (closeTo).
 * @param {(values: number[]) => any} make a new object holding `values`
 * @param {string} op the method's name
 * @param {number[]} a
 * @param {number[]} b
 * @param {ArrayLike<number>} want
 */
export function expectAliasedOperands(make, op, a, b, want) {
  expect(closeTo(make(a)[op](b), want)).toBe(true);
  const A = make(a);
  expect(closeTo(A[op](A, b), want)).toBe(true);
  const B = make(b);
  expect(closeTo(B[op](a, B), want)).toBe(true);
}

/**
 * Distance between two quaternions as rotations: min(|a - b|, |a + b|) (so q and -q are
 * equal). Infinity when a value is NaN.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number}
 */
export function quatDistance(a, b) {
  let dm = 0;
  let dp = 0;
  for (let i = 0; i < 4; i++) {
    dm = Math.max(dm, Math.abs(a[i] - b[i]));
    dp = Math.max(dp, Math.abs(a[i] + b[i]));
  }
  const d = Math.min(dm, dp);
  return Number.isNaN(d) ? Infinity : d;
}

/**
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @param {number} [tol=1e-12]
 * @returns {boolean} true when a and b are the same rotation (a ≈ b or a ≈ -b)
 */
export function quatEqual(a, b, tol = 1e-12) {
  return quatDistance(a, b) <= tol;
}

/**
 * Angle in radians of the rotation that takes unit quaternion a to unit quaternion b:
 * 2·atan2(|a* b|_v, |a · b|).
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number}
 */
export function quatAngle(a, b) {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  // |a ∧ b| via |a|²|b|² - (a·b)², computed as the norm of the antisymmetric part.
  let s = 0;
  for (let i = 0; i < 4; i++) for (let j = i + 1; j < 4; j++) s += (a[i] * b[j] - a[j] * b[i]) ** 2;
  return 2 * Math.atan2(Math.sqrt(s), d);
}

/** @param {ArrayLike<number>} a */
const show = (a) =>
  `[${Array.from(a, (v) => (typeof v === 'number' ? v.toPrecision(17) : String(v))).join(', ')}]`;

expect.extend({
  /**
   * @param {ArrayLike<number>} received
   * @param {ArrayLike<number>} expected
   * @param {number} [tol=1e-12]
   */
  toBeCloseToArray(received, expected, tol = 1e-12) {
    const d = maxRelDiff(received, expected);
    return {
      pass: d <= tol,
      message: () =>
        `expected ${show(received)} ${this.isNot ? 'not ' : ''}to be within ${tol} of ${show(expected)} (max rel. diff ${d})`,
    };
  },
  /**
   * @param {ArrayLike<number>} received
   * @param {ArrayLike<number>} expected
   * @param {number} [tol=1e-12]
   */
  toEqualRotation(received, expected, tol = 1e-12) {
    const d = quatDistance(received, expected);
    return {
      pass: d <= tol,
      message: () =>
        `expected quaternion ${show(received)} ${this.isNot ? 'not ' : ''}to equal ±${show(expected)} within ${tol} (distance ${d})`,
    };
  },
});

// ---- fast-check arbitraries shared by the math tests ----
/** A finite double in [-r, r]. */
export const num = (r = 10) => fc.double({ min: -r, max: r, noNaN: true, noDefaultInfinity: true });
/** An angle in radians in [-2π, 2π]. */
export const angle = () => num(2 * Math.PI);
/** A 3-vector with components in [-r, r]. */
export const vec3 = (r = 10) => fc.tuple(num(r), num(r), num(r));
/** A 3-vector of length at least 1e-3. */
export const nonZeroVec3 = (r = 10) => vec3(r).filter((v) => Math.hypot(...v) > 1e-3);
/** A unit quaternion [x, y, z, w], uniformly spread over directions. */
export const unitQuat = () =>
  fc
    .tuple(num(1), num(1), num(1), num(1))
    .filter((q) => Math.hypot(...q) > 1e-3)
    .map((q) => {
      const l = Math.hypot(...q);
      return q.map((v) => v / l);
    });
/** 16 doubles in [-r, r]: a general (usually invertible) 4x4 matrix. */
export const mat4 = (r = 10) => fc.array(num(r), { minLength: 16, maxLength: 16 });
/** 9 doubles in [-r, r]. */
export const mat3 = (r = 10) => fc.array(num(r), { minLength: 9, maxLength: 9 });
/** A positive scale factor in [lo, hi]. */
export const posScale = (lo = 0.1, hi = 10) => fc.double({ min: lo, max: hi, noNaN: true });

/** A double with magnitude in [1e-3, r] and either sign (safe to divide by). */
export const nz = (r = 10) =>
  fc.tuple(fc.double({ min: 1e-3, max: r, noNaN: true }), fc.boolean()).map(([m, neg]) => (neg ? -m : m));
/** A 3-vector of `nz` components. */
export const nzVec3 = (r = 10) => fc.tuple(nz(r), nz(r), nz(r));
