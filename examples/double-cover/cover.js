// The double-cover page's math, DOM-free: the quaternion path the belt follows, and the
// stereographic projection of the unit 3-sphere used to draw where q is (docs/rotations.md#double-cover).

/**
 * Stereographic projection of a unit quaternion from the point −1 = (0, 0, 0, −1) onto
 * R³ (the hyperplane w = 0): p = (x, y, z) / (1 + w). The identity goes to the origin, the
 * quaternions with w = 0 (half turns) to the unit sphere, and −1 itself to infinity: for
 * w ≤ −1 + 1e-12 the result is null, meaning "at infinity".
 * @param {ArrayLike<number>} q [x, y, z, w], unit length
 * @param {number[]} out receives [px, py, pz]
 * @returns {number[] | null} out, or null at infinity
 */
export function stereographic(q, out) {
  const d = 1 + q[3];
  if (!(d > 1e-12)) return null;
  out[0] = q[0] / d;
  out[1] = q[1] / d;
  out[2] = q[2] / d;
  return out;
}

/**
 * The angle (degrees) the belt's cross-section turns through from the wall (s = 0) to the
 * airplane (s = 1), about the unit axis u. As turned, it is the whole history α. Relaxed,
 * the belt takes the shortest path on the 3-sphere from 1 to q = (u sin(α/2), cos(α/2)):
 * that great arc has length α/2 for α ≤ 360° and 360° − α/2 (the other way round) above,
 * so the belt turns by α or α − 720°: one full turn at α = 360° cannot be undone, two can.
 * @param {number} alphaDeg the angle the airplane was turned, degrees, 0 … 720
 * @param {boolean} relaxed
 */
export function beltTurn(alphaDeg, relaxed) {
  if (!relaxed || alphaDeg <= 360) return alphaDeg;
  return alphaDeg - 720;
}
