// The fallbacks for huge, tiny, zero and non-finite input, in one place (internal: not
// exported from gyrogl/math). Each textbook method of the math classes computes its formula
// first, on sums of squares in [SQ_MIN, SQ_MAX]; outside that range it calls one of these,
// which divide by the largest |component| before squaring.

// Sums of squares in [SQ_MIN, SQ_MAX] are exact enough to use directly: no overflow, their
// reciprocals are normal numbers, and subnormal rounding of a smaller square costs under
// 2^-75 relative. A common path tests this range only; outside it a slow branch divides by
// the largest |component| first.
export const SQ_MIN = 2 ** -1000;
export const SQ_MAX = 2 ** 1000;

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
