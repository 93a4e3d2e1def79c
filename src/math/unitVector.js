// The range of sums of squares that the math classes use without rescaling, and the unit
// vector of (x, y, z) for any finite size (Mat4#lookAt, the matrix path of conventions.js).
// Internal: not exported from gyrogl/math.

// Sums of squares in [SQ_MIN, SQ_MAX] are exact enough to use directly: no overflow, their
// reciprocals are normal numbers, and subnormal rounding of a smaller square costs under
// 2^-75 relative. A common path tests this range only; outside it a slow branch divides by
// the largest |component| first.
export const SQ_MIN = 2 ** -1000;
export const SQ_MAX = 2 ** 1000;
// The same two bounds, for the modules that keep copies of their own: V8 compiles a module's
// own constant into its code, but loads and checks an imported binding at every use (1.3 ns
// of a 20 ns Mat4.inverse).
export const SAFE_SQUARES = /** @type {const} */ ([SQ_MIN, SQ_MAX]);

/**
 * Writes (x, y, z) / |(x, y, z)| into out[o], out[o + 1], out[o + 2] and returns true, or
 * returns false (out untouched) for a zero vector. Any finite size: outside the safe range
 * the components are divided by the largest |component| before the length is taken, so
 * that a subnormal vector keeps its direction (its length rounded to the subnormal grid
 * would not).
 * @param {{ [index: number]: number }} out
 * @param {number} o
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @returns {boolean}
 */
export function normalizeInto(out, o, x, y, z) {
  let l2 = x * x + y * y + z * z;
  if (!(l2 >= SQ_MIN && l2 <= SQ_MAX)) {
    const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
    if (m === 0) return false;
    x /= m;
    y /= m;
    z /= m;
    l2 = x * x + y * y + z * z;
  }
  const l = Math.sqrt(l2);
  out[o] = x / l;
  out[o + 1] = y / l;
  out[o + 2] = z / l;
  return true;
}
