// Shepperd's method, shared by Mat4#decompose and Quat#fromMatrix3 (internal: not exported
// from gyrogl/math). S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and
// Control 1(3), 1978.

/**
 * Writes into out[0..3] the unit quaternion [x, y, z, w] of a rotation R given as c·R: its
 * nine entries (rRC = row R, column C) and `one` = c, any positive factor (decompose passes
 * the product of the column lengths to skip three divisions; 1 for a plain rotation).
 *
 * The largest of 4w², 4x², 4y², 4z² comes from the diagonal, the other components from sums
 * and differences of off-diagonal pairs, so none is found by cancellation. All four are here
 * 4·c·q_n·q (q_n the largest component), a common factor the final normalisation removes:
 * one square root and one division in all.
 * @param {{ [index: number]: number }} out receives [x, y, z, w]
 * @param {number} r00 @param {number} r10 @param {number} r20 column 0 of c·R
 * @param {number} r01 @param {number} r11 @param {number} r21 column 1 of c·R
 * @param {number} r02 @param {number} r12 @param {number} r22 column 2 of c·R
 * @param {number} one c, the positive factor (1 for a plain rotation)
 * @returns {void}
 */
export function quatFromScaledRotation(out, r00, r10, r20, r01, r11, r21, r02, r12, r22, one) {
  const trace = r00 + r11 + r22;
  let x;
  let y;
  let z;
  let w;
  if (trace > 0) {
    w = one + trace;
    x = r21 - r12;
    y = r02 - r20;
    z = r10 - r01;
  } else if (r00 > r11 && r00 > r22) {
    w = r21 - r12;
    x = one + r00 - r11 - r22;
    y = r01 + r10;
    z = r02 + r20;
  } else if (r11 > r22) {
    w = r02 - r20;
    x = r01 + r10;
    y = one + r11 - r00 - r22;
    z = r12 + r21;
  } else {
    w = r10 - r01;
    x = r02 + r20;
    y = r12 + r21;
    z = one + r22 - r00 - r11;
  }
  const k = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = w * k;
}
